#!/usr/bin/env bash
# toolbox_bench.sh [BUILD_DIR] [REPEAT] [N7]: the paper's first two ablation steps on the virtual
# chip, per workload at the paper's N, side by side in one run. A benchmark, not a test: it
# prints, it asserts nothing.
#   - simulated cycles and latency at 500 MHz: asic-tigris (FMT*), asic-tigris+pqr (FMT*) and
#     asic-tigris+pqr+toolbox (Arborist at the workload's beta and MAX_TREE, the Split Detector's
#     histogram form, on both sides); the speedup of each
#     step over asic-tigris, the average active trees, and beside them the paper's ablation
#     (the comparison column: the paper's figures, never used by the model);
#   - whether the chip's Arborist path and cost equal the golden Arborist's (float32);
#   - the host wall time of the chip's Arborist run (the whole `arborist-vp run`) over the golden
#     Arborist's (`arborist plan`, 1 thread, float32) on the same query: the median of REPEAT
#     alternating runs, and their ratio.
# 7d-arm at N7 (default 10000: the paper's N).
source "$(dirname "$0")/bench_common.sh"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", (b > 0 ? a / b : 0)}'; }

printf '| workload | N | tigris cycles | ms | +pqr cycles | ms | +pqr speedup | +toolbox (Arborist) cycles | ms | +toolbox speedup | avg active trees | paper +toolbox | Arborist chip = golden | VP wall s | golden Arborist wall s | VP / golden |\n'
printf '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|\n'
for wl in 2d-city 2d-maze 3d-drone 5d-arm 7d-arm; do
  case "$wl" in 2d-*|3d-*) n=20000; paper="up to 6.3x" ;; 5d-*) n=10000; paper="1.4-1.6x" ;; *) n=$n7; paper="1.4-1.6x" ;; esac
  q=(--workload "$wl" --samples "$n" --seed 1)
  "$vp" run "${q[@]}" --preset asic-tigris --quiet --json "$tmp/t.json" >/dev/null 2>&1 || { echo "| $wl | $n | VP failed (asic-tigris) |"; continue; }
  "$vp" run "${q[@]}" --preset asic-tigris+pqr --quiet --json "$tmp/p.json" >/dev/null 2>&1 || { echo "| $wl | $n | VP failed (+pqr) |"; continue; }
  vp_times=(); g_times=()
  for ((r = 0; r < repeat; ++r)); do
    t0=$(now); "$vp" run "${q[@]}" --planner arborist --split histogram --preset asic-tigris+pqr+toolbox --quiet --json "$tmp/a.json" >/dev/null 2>&1; t1=$(now)
    "$golden" plan "${q[@]}" --planner arborist --split histogram --precision float32 --threads 1 --json "$tmp/g.json" >/dev/null 2>&1; t2=$(now)
    vp_times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    g_times+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')")
  done
  vpw=$(printf '%s\n' "${vp_times[@]}" | median); gw=$(printf '%s\n' "${g_times[@]}" | median)
  tc=$(field "$tmp/t.json" cycles); pc=$(field "$tmp/p.json" cycles); ac=$(field "$tmp/a.json" cycles)
  rounds=$(field "$tmp/a.json" counters.accel.manager.rounds)
  active=$(field "$tmp/a.json" counters.accel.manager.active_trees_sum)
  same="no: chip $(field "$tmp/a.json" path_cost), golden $(field "$tmp/g.json" path_cost)"
  [ "$(path "$tmp/a.json")" = "$(path "$tmp/g.json")" ] && [ "$(field "$tmp/a.json" path_cost)" = "$(field "$tmp/g.json" path_cost)" ] &&
    same="yes, cost $(field "$tmp/a.json" path_cost)"
  printf '| %s | %s | %s | %.3f | %s | %.3f | %sx | %s | %.3f | %sx | %s | %s | %s | %.3f | %.3f | %s |\n' "$wl" "$n" \
    "$tc" "$(field "$tmp/t.json" latency_ms)" "$pc" "$(field "$tmp/p.json" latency_ms)" "$(ratio "$tc" "$pc")" \
    "$ac" "$(field "$tmp/a.json" latency_ms)" "$(ratio "$tc" "$ac")" "$(ratio "$active" "$rounds")" "$paper" "$same" \
    "$vpw" "$gw" "$(ratio "$vpw" "$gw")"
done
