#!/usr/bin/env bash
# kd_build_bench.sh [BUILD_DIR] [N] [SEED]: the worth of the on-chip KD-tree constructor, as the
# paper's Table IV ablation measures it ("we replace accelerator construction with CPU-side
# build while keeping the neighbor search on the accelerator"). A benchmark, not a test: it
# prints, it asserts nothing.
# Per planner (fmt, bfmt, iafmt, iabfmt) on 2d-city (default N 10000, seed 1): the chip's build,
# search and total (latency_ms: START to the result in RAM, the DMA included) in ms at
# accel.clock_hz (500 MHz), with the on-chip constructor (--kd-build chip) and with the firmware
# building every KD-tree on the platform's RV32 core (--kd-build host), the ratio of the totals
# host / on-chip, whether both give the same path and cost, and the paper's figure for that
# ratio in a comparison column (never used by the model).
source "$(dirname "$0")/bench_common.sh"
n="${2:-10000}"
seed="${3:-1}"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", (b > 0 ? a / b : 0)}'; }
# IAFMT*/IABFMT* at 10k: their later node sets need more state, index and tree memory.
big=(--set accel.state_mem.size=2M --set accel.kd.index_mem.size=256K --set accel.kd.tree_mem.size=256K)

echo "2d-city N=$n seed $seed; ms at accel.clock_hz; total = latency_ms (START to the result in RAM)"
printf '| planner | chip build ms | search ms | total ms | host build ms | search ms | total ms | host / chip total | paper Table IV | same path and cost | KD builds |\n'
printf '|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n'
for planner in fmt bfmt iafmt iabfmt; do
  case "$planner" in fmt) paper=7.28x; extra=() ;; bfmt) paper=8.03x; extra=() ;;
                     iafmt) paper=3.27x; extra=("${big[@]}") ;; iabfmt) paper=3.58x; extra=("${big[@]}") ;; esac
  q=(--workload 2d-city --samples "$n" --seed "$seed" --planner "$planner" "${extra[@]}")
  "$vp" run "${q[@]}" --kd-build chip --quiet --json "$tmp/c.json" >/dev/null 2>&1 || { echo "| $planner | VP failed (chip build) |"; continue; }
  "$vp" run "${q[@]}" --kd-build host --quiet --json "$tmp/h.json" >/dev/null 2>&1 || { echo "| $planner | VP failed (host build) |"; continue; }
  same=no
  [ "$(path "$tmp/c.json")" = "$(path "$tmp/h.json")" ] && [ "$(field "$tmp/c.json" path_cost)" = "$(field "$tmp/h.json" path_cost)" ] &&
    [ "$(field "$tmp/c.json" counters.accel.control.expansions)" = "$(field "$tmp/h.json" counters.accel.control.expansions)" ] &&
    same="yes, cost $(field "$tmp/c.json" path_cost)"
  printf '| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %sx | %s | %s | %s |\n' "$planner" \
    "$(field "$tmp/c.json" build.ms)" "$(field "$tmp/c.json" search.ms)" "$(field "$tmp/c.json" latency_ms)" \
    "$(field "$tmp/h.json" build.ms)" "$(field "$tmp/h.json" search.ms)" "$(field "$tmp/h.json" latency_ms)" \
    "$(ratio "$(field "$tmp/h.json" latency_ms)" "$(field "$tmp/c.json" latency_ms)")" "$paper" "$same" \
    "$(field "$tmp/h.json" counters.accel.control.host_build.builds)"
done
