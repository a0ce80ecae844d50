#!/usr/bin/env bash
# jobs_identical.sh VP GRID DIR: --jobs 1 and --jobs 2 store the same results, byte for byte apart
# from each record's timing (wall time, host, worker), and the same results.csv.
set -u
vp="$1"; grid="$2"; dir="$3"
here="$(dirname "$0")"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"; mkdir -p "$dir"
for j in 1 2; do
  "$vp" sweep "$grid" --store "$dir/j$j" --jobs $j >"$dir/j$j.log" 2>&1 || fail "--jobs $j: $(cat "$dir/j$j.log")"
  python3 "$here/store_view.py" "$dir/j$j" >"$dir/j$j.view" || fail "store $j"
done
n="$(grep -c '' "$dir/j1.view")"
[ "$n" -ge 8 ] || fail "$n records"
cmp "$dir/j1.view" "$dir/j2.view" || { diff "$dir/j1.view" "$dir/j2.view" | head -c 2000; fail "the stores differ"; }
cmp "$dir/j1/results.csv" "$dir/j2/results.csv" || fail "the CSVs differ"
# The order of the lines differs (two workers finish in any order); the records do not.
echo "ok: $n points, the same records and CSV with --jobs 1 and --jobs 2"
