#!/usr/bin/env bash
# resume_kill9.sh VP SPEC DIR: a design-space search killed (kill -9) while a trial runs and
# resumed ends with the budget's trials, counted from the study's SQLite storage: every number
# once, all complete, the interrupted trial finished with the parameters it had drawn, no point
# twice in the store, a non-empty Pareto front. An uninterrupted study of the same spec and
# sampler seed gives the same trials (parameters and objectives) and the same front.
source "$(dirname "$0")/common.sh"
budget="$(sed -n 's/^budget = \([0-9]*\).*/\1/p' "$spec")"

"$vp" explore "$spec" --study "$dir/a" --no-plot >"$dir/first.log" 2>&1 &
driver=$!
trap 'kill -9 "$driver" 2>/dev/null' EXIT
# Killed once 5 trials are complete and a sixth or later is running (read from the storage).
"$py" - "$dir/a/study.db" "$driver" <<'PY' || fail "the kill: $(cat "$dir/first.log")"
import os, signal, sqlite3, sys, time
db, pid = sys.argv[1], int(sys.argv[2])
for _ in range(3000):
    try:
        c = sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=0.05)
        states = [s for (s,) in c.execute("select state from trials")]
        c.close()
    except sqlite3.Error:
        states = []
    if states.count("COMPLETE") >= 5 and "RUNNING" in states:
        os.kill(pid, signal.SIGKILL)
        print("killed with %d trials complete, one running" % states.count("COMPLETE"))
        sys.exit(0)
    try:
        alive = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        alive = False
    if not alive:
        sys.exit("the search ended before the kill")
    time.sleep(0.01)
sys.exit("no trial running after 30 s")
PY
wait "$driver" 2>/dev/null
# The trial seen running may have completed in the moment before the kill landed: the resume must
# finish an interrupted trial only when the storage holds one.
running="$("$py" -c 'import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); print(c.execute("select count(*) from trials where state = ?", ("RUNNING",)).fetchone()[0])' "$dir/a/study.db")"
"$vp" explore "$spec" --study "$dir/a" >"$dir/a.out" 2>"$dir/second.log" || fail "the resume: $(cat "$dir/second.log")"
if [ "$running" -gt 0 ]; then
  grep -q "was interrupted: finishing it" "$dir/second.log" || fail "no interrupted trial resumed: $(head -3 "$dir/second.log")"
fi
"$vp" explore "$spec" --study "$dir/b" --no-plot >"$dir/b.out" 2>"$dir/b.log" || fail "the second study: $(cat "$dir/b.log")"
"$py" - "$dir" "$budget" <<'PY' || fail "study check"
import json, sqlite3, sys
d, budget = sys.argv[1], int(sys.argv[2])
def trials(study):
    c = sqlite3.connect(d + "/%s/study.db" % study)
    rows = c.execute("select trial_id, number, state from trials order by number").fetchall()
    out = {}
    for tid, number, state in rows:
        params = dict(c.execute("select param_name, param_value from trial_params where trial_id=?", (tid,)))
        values = [v for (v,) in c.execute("select value from trial_values where trial_id=? order by objective",
                                          (tid,))]
        out.setdefault(number, []).append((state, params, values))
    return out
a, b = trials("a"), trials("b")
assert sorted(a) == list(range(budget)), ("trial numbers", sorted(a))
assert all(len(v) == 1 for v in a.values()), "a trial number twice"
assert all(v[0][0] == "COMPLETE" for v in a.values()), [(n, v[0][0]) for n, v in a.items()]
assert a == b, "the resumed study differs from the uninterrupted one"
keys = [json.loads(l)["key"] for l in open(d + "/a/store/results.jsonl") if l.strip()]
assert len(keys) == len(set(keys)), "a point twice in the store"
front = json.load(open(d + "/a/front.json"))
assert front["front"] and front["complete"] == budget, front
assert front == json.load(open(d + "/b/front.json")), "the fronts differ"
print("trials %d, all complete, no duplicate; store points %d, none twice; front %d, dominating the reference %d"
      % (len(a), len(keys), len(front["front"]), len(front["dominating"])))
PY
grep -q "^Pareto front: [1-9]" "$dir/a.out" || fail "no front printed: $(cat "$dir/a.out")"
[ -s "$dir/a/plots/front.png" ] && [ -s "$dir/a/plots/front.svg" ] || fail "no front plot"
echo "ok: killed, resumed to $budget trials; the same trials and front as an uninterrupted study"
