#!/usr/bin/env bash
# slurm_array.sh VP GRID DIR: the grid as one 4-task `sbatch --array` job on a real local Slurm
# (slurm_cluster.sh: munged, slurmctld and slurmd started here and stopped on exit), followed
# with --wait; every task appends into the same store, and the store holds the same records
# (apart from timing) and the same CSV as the local backend's. A rerun submits nothing.
set -u
vp="$1"; grid="$2"; dir="$3"
here="$(cd "$(dirname "$0")" && pwd)"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"; mkdir -p "$dir"
source "$here/slurm_cluster.sh"
trap slurm_cluster_stop EXIT
slurm_cluster_start "$dir/cluster" || exit 1

"$vp" sweep "$grid" --store "$dir/local" --jobs 2 >"$dir/local.log" 2>&1 || fail "local: $(cat "$dir/local.log")"
"$vp" sweep "$grid" --store "$dir/slurm" --backend slurm --jobs 4 --wait >"$dir/slurm.log" 2>&1 \
  || fail "slurm: $(cat "$dir/slurm.log"; cat "$dir"/slurm/slurm/*.out 2>/dev/null)"
grep -q "as Slurm array job [0-9]* (4 tasks)" "$dir/slurm.log" || fail "not a 4-task array: $(cat "$dir/slurm.log")"
total="$(grep -c '' "$dir/local/results.jsonl")"
grep -q "$total points: $total ok, 0 failed, 0 missing" "$dir/slurm.log" || fail "summary: $(tail -3 "$dir/slurm.log")"
# Four tasks wrote into the store, each its own slice.
workers="$(python3 -c 'import json, sys
print(len({json.loads(l)["timing"]["worker"].split(":")[1] for l in open(sys.argv[1])}))' "$dir/slurm/results.jsonl")"
[ "$workers" = 4 ] || fail "$workers array tasks wrote results, expected 4"
python3 "$here/store_view.py" "$dir/local" >"$dir/local.view" && python3 "$here/store_view.py" "$dir/slurm" >"$dir/slurm.view" \
  || fail "store view"
cmp "$dir/local.view" "$dir/slurm.view" || { diff "$dir/local.view" "$dir/slurm.view" | head -c 2000; fail "records differ"; }
cmp "$dir/local/results.csv" "$dir/slurm/results.csv" || fail "the CSVs differ"
"$vp" sweep "$grid" --store "$dir/slurm" --backend slurm --jobs 4 --wait >"$dir/again.log" 2>&1 || fail "rerun"
grep -q "submitted" "$dir/again.log" && fail "the rerun submitted a job: $(cat "$dir/again.log")"
echo "ok: $total points in a 4-task Slurm array, the same records and CSV as the local backend"
