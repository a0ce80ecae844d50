#!/usr/bin/env bash
# failing_point.sh VP GRID DIR: a point the VP refuses is recorded with its exit code and error,
# the sweep goes on to the other point and exits 1; a rerun skips both, --retry-failed reruns it.
set -u
vp="$1"; grid="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"
"$vp" sweep "$grid" --store "$dir" >"$dir.log" 2>&1; rc=$?
[ $rc = 1 ] || fail "exit code $rc, expected 1: $(cat "$dir.log")"
grep -q "2 points: 1 ok, 1 failed" "$dir.log" || fail "summary: $(tail -2 "$dir.log")"
python3 - "$dir" <<'PY' || fail "the failed record"
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1] + "/results.jsonl")]
bad = [r for r in recs if r["status"] == "failed"]
good = [r for r in recs if r["status"] == "ok"]
assert len(bad) == 1 and len(good) == 1, recs
assert bad[0]["exit_code"] == 2 and bad[0]["point"]["options"]["samples"] == "1", bad[0]
assert "--samples 1: the connection radius" in bad[0]["error"], bad[0]["error"]
assert good[0]["result"]["cycles"] > 0
PY
grep -q "^[0-9a-f]*,failed,2,2d-city,fmt,1," "$dir/results.csv" || fail "the CSV row: $(cat "$dir/results.csv")"
"$vp" sweep "$grid" --store "$dir" >"$dir.log" 2>&1
grep -q "2 already in the store, 0 to run" "$dir.log" || fail "the rerun ran points: $(head -1 "$dir.log")"
"$vp" sweep "$grid" --store "$dir" --retry-failed >"$dir.log" 2>&1
grep -q "1 already in the store, 1 to run" "$dir.log" || fail "--retry-failed: $(head -1 "$dir.log")"
echo "ok: the failing point recorded (exit code 2, its error), the other one run"
