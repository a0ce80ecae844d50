#!/bin/sh
# timeline.sh ARBORIST_VP OUTDIR [arborist-vp run options...]
# --timeline FILE.json (docs/cli.md): the Chrome/Perfetto trace of one run.
# - recording changes nothing: the result (minus its provenance line) is the same bytes with and
#   without --timeline;
# - the trace parses as JSON and holds a track (thread_name) for every block and unit, each block
#   at least one slice, the control unit's phases LOAD, BUILD, SEARCH, WRITEBACK spanning the
#   query's cycles, slices of non-negative duration within the run's simulated time, counters;
# - the same run gives the same bytes twice;
# - a path in a folder that does not exist: a message naming --timeline, exit code 2, and the
#   result is still written.
set -u
vp=$1; out=$2; shift 2
mkdir -p "$out"
d="$out/timeline"
rm -rf "$d" && mkdir -p "$d"
fail() { echo "FAIL: $*"; exit 1; }
run() {  # run NAME [extra options]: NAME.json (the result), NAME.log
  n=$1; shift
  "$vp" run "$@" --quiet --json "$d/$n.json" >"$d/$n.log" 2>&1
}
strip() { grep -v '^  "provenance": {' "$1"; }

run plain "$@" || { cat "$d/plain.log"; fail "the run without --timeline failed"; }
run t1 "$@" --timeline "$d/t1.trace.json" || { cat "$d/t1.log"; fail "the run with --timeline failed"; }
run t2 "$@" --timeline "$d/t2.trace.json" || { cat "$d/t2.log"; fail "the second run with --timeline failed"; }
strip "$d/plain.json" >"$d/plain.cmp"
strip "$d/t1.json" >"$d/t1.cmp"
cmp -s "$d/plain.cmp" "$d/t1.cmp" ||
  fail "the result differs with --timeline: $(diff "$d/plain.cmp" "$d/t1.cmp" | head -5)"
cmp -s "$d/t1.trace.json" "$d/t2.trace.json" || fail "two timelines of the same run differ"

python3 - "$d/t1.trace.json" "$d/t1.json" <<'EOF' || fail "the timeline's content"
import json, sys
trace = json.load(open(sys.argv[1]))
result = json.load(open(sys.argv[2]))
assert trace["displayTimeUnit"] == "ns", "displayTimeUnit"
ev = trace["traceEvents"]
procs = {e["pid"]: e["args"]["name"] for e in ev if e["ph"] == "M" and e["name"] == "process_name"}
threads = {}
for e in ev:
    if e["ph"] == "M" and e["name"] == "thread_name":
        threads.setdefault(procs[e["pid"]], []).append(e["args"]["name"])
want = ["control", "dma", "kd.constructor", "kd.search", "tree", "min_connect", "collision", "split", "arbiter"]
for b in want:
    assert b in threads, "no track of block " + b
assert any(t.startswith("TTU ") for t in threads["kd.search"]), "no Top-Tree Unit track"
assert any(t.startswith("BU ") for t in threads["kd.search"]), "no Bucket Unit track"
end = trace["otherData"]["end_us"]
eps = 1e-6
slices = [e for e in ev if e["ph"] == "X"]
busy = set()
for e in slices:
    assert e["dur"] >= 0, "negative duration: %r" % e
    assert e["ts"] >= 0 and e["ts"] + e["dur"] <= end + eps, "outside the run (0 .. %s us): %r" % (end, e)
    busy.add(procs[e["pid"]])
idle = [b for b in want if b not in busy]
assert not idle, "blocks without a slice: %s" % idle
phases = {e["name"]: e for e in slices if procs[e["pid"]] == "control"}
for p in ("LOAD", "BUILD", "SEARCH", "WRITEBACK"):
    assert p in phases, "no phase " + p
span = phases["WRITEBACK"]["ts"] + phases["WRITEBACK"]["dur"] - phases["LOAD"]["ts"]
latency_us = result["latency_ms"] * 1e3
assert abs(span - latency_us) < 0.0021, "the phases span %s us, the query %s us" % (span, latency_us)
counters = {e["name"] for e in ev if e["ph"] == "C"}
for c in ("expansions", "open nodes"):
    assert c in counters, "no counter " + c
print("%d tracks, %d slices, %d counter samples, phases span %.3f us" %
      (sum(len(t) for t in threads.values()), len(slices), sum(e["ph"] == "C" for e in ev), span))
EOF

bad="$d/no/such/folder/t.json"
run bad "$@" --timeline "$bad"
rc=$?
[ "$rc" = 2 ] || { cat "$d/bad.log"; fail "a timeline path in a missing folder: exit code $rc, expected 2"; }
grep -q -- "--timeline $bad" "$d/bad.log" || { cat "$d/bad.log"; fail "the message does not name --timeline $bad"; }
[ -f "$d/bad.json" ] || fail "the result was not written when the timeline could not be"
strip "$d/bad.json" >"$d/bad.cmp"
cmp -s "$d/plain.cmp" "$d/bad.cmp" || fail "the result differs when the timeline cannot be written"
echo "timeline ok: same result with and without it, deterministic, a missing folder refused"
