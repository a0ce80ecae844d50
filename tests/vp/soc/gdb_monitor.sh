#!/usr/bin/env bash
# gdb_monitor.sh VP PLAN_ELF REGS_DEF: gdb's `monitor` commands on a planning run. Before the
# query: the counter window is empty and STATUS idle. At exit (the query done): `monitor regs`
# lists every register of the register map (REGS_DEF) by name with every field decoded,
# STATUS shows DONE and State::DONE, NUM_SAMPLES the sample count, float32 registers their
# number; `monitor counters` and `monitor counters window` give accel.cycles as the JSON
# result's cycles, the window one line per COUNTER_COUNT; unknown commands and registers get
# a message; after the detach the run ends normally.
set -u
vp="$1"; elf="$2"; def="$3"
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
vpid=""; dir="$(mktemp -d)"; trap 'rm -rf "$dir"; [ -z "$vpid" ] || kill "$vpid" 2>/dev/null' EXIT
fail() { echo "FAIL: $1"; exit 1; }
# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
start_vp_gdb 120 --workload 2d-maze --samples 300 --seed 3 --json "$dir/plan.json"
cat >"$dir/monitor.gdb" <<GDB
set architecture riscv:rv32
target remote 127.0.0.1:$port
echo ==help\n
monitor help
echo ==before\n
monitor counters window
monitor regs status
break exit
continue
echo ==regs\n
monitor regs
echo ==end\n
monitor regs radius
echo ==counters\n
monitor counters
echo ==window\n
monitor counters window
echo ==end\n
monitor regs NO_SUCH_REG
monitor frobnicate
detach
GDB
timeout -k 2 100 gdb-multiarch -nx -batch -x "$dir/monitor.gdb" "$elf" >"$dir/gdb.out" 2>&1
wait "$vpid"; vprc=$?; vpid=""
section() { awk -v s="==$1" '$0 == s {on = 1; next} /^==/ {on = 0} on' "$dir/gdb.out"; }
section help | grep -qE '^  regs \[NAME\]' || fail "monitor help does not list regs"
section help | grep -qE '^  counters window' || fail "monitor help does not list counters window"
section before | grep -q "(empty: no query has ended yet)" || fail "the window before the query"
section before | grep -qE '^    \.DONE = 0$' || fail "STATUS.DONE before the query"
section regs >"$dir/regs.txt"
[ -s "$dir/regs.txt" ] || { cat "$dir/gdb.out"; fail "no monitor regs output"; }
# Every register and field of the map, by name, in the map's order.
grep -oE '^ARBORIST_REG\([A-Z0-9_]+' "$def" | sed 's/ARBORIST_REG(//' >"$dir/def_regs"
grep -oE '^[A-Z][A-Z0-9_]+ +\+0x' "$dir/regs.txt" | awk '{print $1}' >"$dir/shown_regs"
diff "$dir/def_regs" "$dir/shown_regs" >/dev/null || fail "monitor regs does not list the map's registers"
[ "$(grep -cE '^ARBORIST_FIELD\(' "$def")" -eq "$(grep -cE '^    \.[A-Z0-9_]+ = ' "$dir/regs.txt")" ] ||
  fail "monitor regs does not decode every field"
grep -A5 -E '^STATUS ' "$dir/regs.txt" | grep -qE '^    \.DONE = 1$' || fail "STATUS.DONE after the query"
grep -A5 -E '^STATUS ' "$dir/regs.txt" | grep -qE '^    \.STATE = [0-9]+ \(0x[0-9a-f]+\) State::DONE$' ||
  fail "STATUS.STATE is not decoded as State::DONE"
grep -qE '^NUM_SAMPLES +\+0x050 RW  0x0000012c$' "$dir/regs.txt" || fail "NUM_SAMPLES is not 300"
grep -qE '^VARIANT .*' "$dir/regs.txt" && grep -A1 -E '^VARIANT ' "$dir/regs.txt" | grep -q 'Variant::FMT' ||
  fail "VARIANT is not decoded"
grep -qE '^RADIUS +\+0x058 RW  0x[0-9a-f]{8}  float32 [0-9.]+$' "$dir/gdb.out" || fail "monitor regs radius"
cycles="$("$json" get "$dir/plan.json" cycles)"
[ -n "$cycles" ] && [ "$cycles" -gt 0 ] || fail "no cycles in the JSON result"
section counters | grep -qE "^accel\.cycles +$cycles\$" || fail "monitor counters: accel.cycles is not $cycles"
section window >"$dir/window.txt"
grep -qE "^accel\.cycles +$cycles\$" "$dir/window.txt" || fail "monitor counters window: accel.cycles"
count="$(grep -oE '^COUNTER_COUNT +\+0x1a0 RO  0x[0-9a-f]{8}' "$dir/regs.txt" | grep -oE '0x[0-9a-f]{8}$')"
[ -n "$count" ] || fail "no COUNTER_COUNT"
[ "$(grep -cE '^accel\.' "$dir/window.txt")" -eq "$((count))" ] || fail "the window does not have COUNTER_COUNT lines"
grep -q "no accelerator register is called 'NO_SUCH_REG'" "$dir/gdb.out" || fail "unknown register message"
grep -q "unknown command 'frobnicate'" "$dir/gdb.out" || fail "unknown command message"
grep -q "detached" "$dir/gdb.out" || fail "no detach"
[ "$vprc" -eq 0 ] || { tail -20 "$dir/vp.err"; fail "VP exit code $vprc after the detach"; }
echo "ok: monitor regs / counters; $(wc -l <"$dir/shown_regs") registers, $((count)) counters"
