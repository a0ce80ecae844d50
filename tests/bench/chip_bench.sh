#!/usr/bin/env bash
# chip_bench.sh [BUILD_DIR] [REPEAT] [N7]: the virtual chip per workload, side by side in one
# run. A benchmark, not a test: it prints, it asserts nothing.
#   - simulated accelerator cycles and latency at the accelerator clock for asic-tigris and
#     asic-tigris+pqr, the speedup of +pqr over the baseline, and beside it the paper's PQR
#     ablation range (the comparison column: the paper's figure, never used by the model);
#   - the VP's host wall time (the whole `arborist-vp run`, firmware included) beside the golden
#     FMT* (float32) on the same query (`arborist plan --planner fmt`, whole process too), the
#     median of REPEAT alternating runs, and their ratio.
# The embedded workloads at the paper's N (7d-arm at N7, default 10000).
source "$(dirname "$0")/bench_common.sh"

printf '| workload | N | cost (chip = golden) | asic-tigris cycles | ms | asic-tigris+pqr cycles | ms | PQR speedup | paper PQR ablation | VP wall s | golden FMT* wall s | VP / golden |\n'
printf '|---|---:|---|---:|---:|---:|---:|---:|---|---:|---:|---:|\n'
for wl in 2d-city 2d-maze 3d-drone 5d-arm 7d-arm; do
  case "$wl" in 2d-*|3d-*) n=20000 ;; 5d-*) n=10000 ;; *) n=$n7 ;; esac
  "$vp" run --workload "$wl" --samples "$n" --preset asic-tigris --quiet --json "$tmp/t.json" >/dev/null 2>&1 || { echo "| $wl | $n | VP failed | | | | | | | | | |"; continue; }
  vp_times=(); g_times=()
  for ((r = 0; r < repeat; ++r)); do
    t0=$(now); "$vp" run --workload "$wl" --samples "$n" --preset asic-tigris+pqr --quiet --json "$tmp/p.json" >/dev/null 2>&1; t1=$(now)
    "$golden" plan --workload "$wl" --samples "$n" --planner fmt --precision float32 --json "$tmp/g.json" >/dev/null 2>&1; t2=$(now)
    vp_times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    g_times+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')")
  done
  vpw=$(printf '%s\n' "${vp_times[@]}" | median); gw=$(printf '%s\n' "${g_times[@]}" | median)
  tc=$(field "$tmp/t.json" cycles); tl=$(field "$tmp/t.json" latency_ms)
  pc=$(field "$tmp/p.json" cycles); pl=$(field "$tmp/p.json" latency_ms)
  gc=$(field "$tmp/g.json" path_cost); cc=$(field "$tmp/p.json" path_cost); tcc=$(field "$tmp/t.json" path_cost)
  same=$([ "$gc" = "$cc" ] && [ "$gc" = "$tcc" ] && echo "$cc (both equal)" || echo "tigris $tcc, +pqr $cc, golden $gc")
  printf '| %s | %s | %s | %s | %.3f | %s | %.3f | %.2fx | 1.2-2.4x | %.3f | %.3f | %.1f |\n' "$wl" "$n" "$same" "$tc" "$tl" "$pc" "$pl" \
    "$(awk -v a="$tc" -v b="$pc" 'BEGIN {print a / b}')" "$vpw" "$gw" "$(awk -v a="$vpw" -v b="$gw" 'BEGIN {print a / b}')"
done
