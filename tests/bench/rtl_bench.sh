#!/usr/bin/env bash
# rtl_bench.sh [BUILD_DIR] [REPEAT] [each]: the host wall time of the whole chip with its RTL blocks
# swapped in (every block of ArboristAccel::rtl_blocks(), accel.<block>.model=rtl) over the
# all-TLM chip, on the same Arborist query (2d-city, 20k samples, the Toolbox preset, the Split
# Detector in histogram mode, which its RTL implements): the median of REPEAT alternating runs,
# and whether the two results are equal; with `each`, also a row per block with its RTL alone.
# A benchmark, not a test: it prints, it asserts nothing.
source "$(dirname "$0")/bench_common.sh"
each="${3:-}"
blocks=$("$vp" params | awk '$1 ~ /^accel\..*\.model$/ && /rtl: its Verilated RTL/ {print $1}')
q=(--workload 2d-city --samples 20000 --seed 1 --planner arborist --preset asic-tigris+pqr+toolbox --split histogram
   --quiet)
printf '| RTL blocks | cycles | all-TLM wall s | with RTL wall s | RTL / TLM | path, cost, cycles, counters equal |\n'
printf '|---|---:|---:|---:|---:|---|\n'
# One row: the parameters named (accel.<block>.model) on their RTL against the all-TLM chip.
row() {
  local sets=() t_tlm=() t_rtl=() t0 t1 t2 a b same r p
  for p in "$@"; do sets+=(--set "$p=rtl"); done
  for ((r = 0; r < repeat; ++r)); do
    t0=$(now); "$vp" run "${q[@]}" --json "$tmp/tlm.json" >/dev/null 2>&1; t1=$(now)
    "$vp" run "${q[@]}" "${sets[@]}" --json "$tmp/rtl.json" >/dev/null 2>&1; t2=$(now)
    t_tlm+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    t_rtl+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')")
  done
  a=$(printf '%s\n' "${t_tlm[@]}" | median); b=$(printf '%s\n' "${t_rtl[@]}" | median)
  same=no
  [ "$(field "$tmp/tlm.json" cycles)" = "$(field "$tmp/rtl.json" cycles)" ] &&
    [ "$(field "$tmp/tlm.json" path_cost)" = "$(field "$tmp/rtl.json" path_cost)" ] &&
    [ "$(field "$tmp/tlm.json" counters)" = "$(field "$tmp/rtl.json" counters)" ] && same=yes
  printf '| %s | %s | %.3f | %.3f | %.2fx | %s |\n' "$(echo "$@" | sed 's/accel\.//g; s/\.model//g; s/ /, /g')" \
    "$(field "$tmp/rtl.json" cycles)" "$a" "$b" "$(awk -v a="$b" -v b="$a" 'BEGIN {print a / b}')" "$same"
}
# shellcheck disable=SC2086
row $blocks
if [ "$each" = each ]; then
  for p in $blocks; do row "$p"; done
fi
