#!/usr/bin/env bash
# resume_kill9.sh VP GRID DIR: kill -9 of the sweep driver mid-sweep loses nothing and duplicates
# nothing. The driver is killed once part of the store is written (its running points die with
# it); a torn last line is appended as a crash mid-write would leave it; the rerun runs only the
# missing points. Counted from the store: every point of the grid once, none twice.
set -u
vp="$1"; grid="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"; mkdir -p "$dir"
store="$dir/store"
total="$("$vp" sweep "$grid" --store "$dir/dry" --dry-run | wc -l)"
[ "$total" -ge 8 ] || fail "the grid has $total points"
lines() { [ -f "$store/results.jsonl" ] && grep -c '' "$store/results.jsonl" || echo 0; }

"$vp" sweep "$grid" --store "$store" --jobs 2 >"$dir/first.log" 2>&1 &
driver=$!
for _ in $(seq 600); do [ "$(lines)" -ge 3 ] && break; sleep 0.02; done
kill -9 "$driver" 2>/dev/null || fail "the driver ended before the kill: $(cat "$dir/first.log")"
wait "$driver" 2>/dev/null
before="$(lines)"
[ "$before" -ge 3 ] && [ "$before" -lt "$total" ] || fail "$before of $total points stored at the kill"
# The driver's points die with it (PR_SET_PDEATHSIG): no run of this store is left behind.
sleep 0.3
for c in /proc/[0-9]*/cmdline; do
  tr '\0' ' ' <"$c" 2>/dev/null | grep -q -- "--json $store/tmp/" && fail "a point outlived the driver: $c"
done
printf '{"key":"torn' >>"$store/results.jsonl"  # a line cut short by a crash mid-write

"$vp" sweep "$grid" --store "$store" --jobs 2 >"$dir/second.log" 2>&1 || fail "the rerun: $(cat "$dir/second.log")"
grep -q "$total points, $before already in the store, $((total - before)) to run" "$dir/second.log" \
  || fail "the rerun did not skip the stored points: $(head -1 "$dir/second.log")"
python3 - "$store" "$dir/dry" "$vp" "$grid" <<'PY' || fail "store check"
import json, subprocess, sys
store, dry, vp, grid = sys.argv[1:]
keys = [l.split()[0] for l in subprocess.run([vp, "sweep", grid, "--store", dry, "--dry-run"], capture_output=True,
                                               text=True, check=True).stdout.splitlines()]
seen, torn = [], 0
for line in open(store + "/results.jsonl"):
    try:
        r = json.loads(line)
    except ValueError:
        torn += 1
        continue
    assert r["status"] == "ok", r
    seen.append(r["key"])
lost = set(keys) - set(seen)
dup = len(seen) - len(set(seen))
print("points %d, stored %d, lost %d, duplicated %d, torn lines ignored %d" % (len(keys), len(seen), len(lost), dup,
                                                                                torn))
sys.exit(0 if not lost and not dup and torn == 1 and set(seen) == set(keys) else 1)
PY
[ "$(grep -c '' "$store/results.csv")" = "$((total + 1))" ] || fail "results.csv rows"
echo "ok: killed at $before of $total points; the rerun ran $((total - before)), 0 lost, 0 duplicated"
