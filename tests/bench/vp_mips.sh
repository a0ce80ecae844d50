#!/usr/bin/env bash
# vp_mips.sh [BUILD_DIR]: the host core's speed in MIPS on the compute-bound loop_bench image
# (100M instructions), with DMI and the quantum on and off, side by side in one run. A benchmark,
# not a test: it prints, it asserts nothing about speed. Every row must show the same
# instructions, cycles and simulated time (that part is checked by ctest, vp.dmi_quantum_*).
set -u
build="${1:-$(dirname "$0")/../../build/release}"
vp="$build/vp/arborist-vp"
elf="$build/firmware/apps/loop_bench/loop_bench.elf"
[ -x "$vp" ] && [ -f "$elf" ] || { echo "build first: $vp, $elf" >&2; exit 2; }
printf '| DMI | quantum | instructions | cycles | simulated | host s | MIPS |\n|---|---|---:|---:|---|---:|---:|\n'
for dmi in true false; do
  for q in 1000 10 100000; do
    line="$("$vp" run --firmware "$elf" --set core.dmi=$dmi --set core.quantum_ns=$q 2>&1 >/dev/null | grep 'instructions')"
    ins="$(sed -E 's/.*; ([0-9]+) instructions.*/\1/' <<<"$line")"
    cyc="$(sed -E 's/.* ([0-9]+) cycles.*/\1/' <<<"$line")"
    sim="$(sed -E 's/.*simulated ([^,]+),.*/\1/' <<<"$line")"
    host="$(sed -E 's/.*host ([0-9.]+) s.*/\1/' <<<"$line")"
    mips="$(sed -E 's/.*\(([0-9.]+) MIPS\).*/\1/' <<<"$line")"
    printf '| %s | %s ns | %s | %s | %s | %s | %s |\n' "$dmi" "$q" "$ins" "$cyc" "$sim" "$host" "$mips"
  done
done
