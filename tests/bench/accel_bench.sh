#!/usr/bin/env bash
# accel_bench.sh [BUILD_DIR] [REPEAT] [N7]: the full design point (preset arborist-accel,
# Arborist at the workload's beta, MAX_TREE and L) per workload, side by side in one run. A
# benchmark, not a test: it prints, it asserts nothing.
#   - cycles and latency at 500 MHz, the speedup over asic-tigris (FMT*) on the same query, the
#     speculation's issue and flush counts, and beside them the paper's full-design speedup
#     (the comparison column: the paper's figure, never used by the model);
#   - the VP's host wall time (the whole `arborist-vp run`) beside the golden Arborist (float32,
#     one thread) on the same query, the median of REPEAT alternating runs, their ratio, and
#     issue 11's target for it (4x on 2d-city, 8x on 7d-arm).
# The embedded workloads at the paper's N (7d-arm at N7, default 10000).
source "$(dirname "$0")/bench_common.sh"

printf '| workload | N | cost (chip = golden) | arborist-accel cycles | ms | asic-tigris cycles | speedup | paper | issued | flushed | VP wall s | golden Arborist 1T wall s | VP / golden | target |\n'
printf '|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n'
for wl in 2d-city 2d-maze 3d-drone 5d-arm 7d-arm; do
  case "$wl" in 2d-*|3d-*) n=20000 ;; 5d-*) n=10000 ;; *) n=$n7 ;; esac
  case "$wl" in 2d-city) paper=15.0x; target=4x ;; 2d-maze) paper=14.9x; target= ;; 3d-drone) paper=14.1x; target= ;;
                5d-arm) paper=3.9-4.2x; target= ;; *) paper=3.9-4.2x; target=8x ;; esac
  "$vp" run --workload "$wl" --samples "$n" --preset asic-tigris --quiet --json "$tmp/t.json" >/dev/null 2>&1 || { echo "| $wl | $n | VP failed |||||||||||"; continue; }
  vp_times=(); g_times=()
  for ((r = 0; r < repeat; ++r)); do
    t0=$(now); "$vp" run --workload "$wl" --samples "$n" --planner arborist --preset arborist-accel --quiet --json "$tmp/a.json" >/dev/null 2>&1; t1=$(now)
    "$golden" plan --workload "$wl" --samples "$n" --planner arborist --threads 1 --precision float32 --json "$tmp/g.json" >/dev/null 2>&1; t2=$(now)
    vp_times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    g_times+=("$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')")
  done
  vpw=$(printf '%s\n' "${vp_times[@]}" | median); gw=$(printf '%s\n' "${g_times[@]}" | median)
  ac=$(field "$tmp/a.json" cycles); al=$(field "$tmp/a.json" latency_ms); tc=$(field "$tmp/t.json" cycles)
  gc=$(field "$tmp/g.json" path_cost); cc=$(field "$tmp/a.json" path_cost)
  same=$([ "$gc" = "$cc" ] && [ "$(path "$tmp/g.json")" = "$(path "$tmp/a.json")" ] && echo "$cc (equal)" || echo "chip $cc, golden $gc")
  printf '| %s | %s | %s | %s | %.3f | %s | %.2fx | %s | %s | %s | %.3f | %.3f | %.1f | %s |\n' "$wl" "$n" "$same" "$ac" "$al" "$tc" \
    "$(awk -v a="$tc" -v b="$ac" 'BEGIN {print a / b}')" "$paper" "$(field "$tmp/a.json" counters.accel.lpe.rob.issued)" \
    "$(field "$tmp/a.json" counters.accel.lpe.rob.flushed)" "$vpw" "$gw" "$(awk -v a="$vpw" -v b="$gw" 'BEGIN {print a / b}')" \
    "${target:--}"
done
