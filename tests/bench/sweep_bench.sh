#!/usr/bin/env bash
# sweep_bench.sh [BUILD_DIR] [POINTS] [SAMPLES]: arborist-vp sweep's throughput with 1 and 2 local
# workers, and the Slurm backend's per-point overhead against the local one (on a one-node Slurm
# of this machine, started and stopped here: tests/sweep/slurm_cluster.sh). The grid is POINTS
# seeds (default 16) of 2d-city at N = SAMPLES (default 10000) on the paper's preset. A benchmark,
# not a test: it prints a markdown table and asserts nothing about speed. Each row is a fresh
# store; wall time includes the grid check (two `arborist-vp params` runs).
set -u
build="${1:-$(dirname "$0")/../../build/release}"
points="${2:-16}"
samples="${3:-10000}"
vp="$build/vp/arborist-vp"
[ -x "$vp" ] || { echo "build first: $vp" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"
source "$here/../sweep/slurm_cluster.sh"
trap 'slurm_cluster_stop; rm -rf "$tmp"' EXIT
seeds="$(seq -s, 1 "$points")"
cat >"$tmp/grid.toml" <<GRID
[fixed]
workload = "2d-city"
samples = $samples
planner = "arborist"
preset = "asic-tigris+pqr+toolbox"
[axes]
seed = [$seeds]
GRID
now() { date +%s.%N; }
row() {  # row NAME ARGS...: one sweep into a fresh store; prints NAME and its wall seconds
  local name="$1"; shift
  local t0 t1
  t0="$(now)"
  "$vp" sweep "$tmp/grid.toml" --store "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; exit 1; }
  t1="$(now)"
  echo "$name $(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')"
}
results=()
results+=("$(row local-1 --jobs 1)")
results+=("$(row local-2 --jobs 2)")
slurm_cluster_start "$tmp/cluster" >&2 || exit 1
results+=("$(row slurm-2 --backend slurm --jobs 2 --wait)")
results+=("$(row slurm-$points --backend slurm --jobs "$points" --wait)")
base="$(echo "${results[0]}" | cut -d' ' -f2)"
local2="$(echo "${results[1]}" | cut -d' ' -f2)"
echo "sweep of $points points (2d-city, N = $samples, arborist, asic-tigris+pqr+toolbox), $(nproc) CPUs"
echo
printf '| backend | workers / array tasks | wall s | points/s | speedup vs 1 local worker | overhead vs local, 2 workers, s/point |\n'
printf '|---|---:|---:|---:|---:|---:|\n'
for r in "${results[@]}"; do
  awk -v name="${r% *}" -v wall="${r#* }" -v base="$base" -v local2="$local2" -v n="$points" 'BEGIN {
    split(name, f, "-")
    over = name == "local-1" ? "-" : sprintf("%.3f", (wall - local2) / n)
    printf "| %s | %s | %.2f | %.2f | %.2fx | %s |\n", f[1], f[2], wall, n / wall, base / wall, over
  }'
done
