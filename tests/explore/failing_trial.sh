#!/usr/bin/env bash
# failing_trial.sh VP SPEC DIR: a trial whose point fails is a FAIL trial with its error, counted
# against the budget, and the search goes on; --trials extends a finished study. Counted from
# the storage: 4 trials, numbers 0..3; the failed ones drew the one Tree Unit the planner refuses.
source "$(dirname "$0")/common.sh"
"$vp" explore "$spec" --study "$dir/s" --no-plot >"$dir/first.out" 2>"$dir/first.log" || fail "$(cat "$dir/first.log")"
"$vp" explore "$spec" --study "$dir/s" --trials 4 --no-plot >"$dir/out" 2>"$dir/log" || fail "$(cat "$dir/log")"
grep -q "2 of 4 trials done" "$dir/log" || fail "the extension did not resume: $(head -1 "$dir/log")"
"$py" - "$dir/s/study.db" "$dir/out" <<'PY' || fail "study check: $(cat "$dir/out")"
import json, sqlite3, sys
c = sqlite3.connect(sys.argv[1])
rows = c.execute("select t.number, t.state, p.param_value from trials t join trial_params p "
                 "on p.trial_id = t.trial_id order by t.number").fetchall()
errors = dict(c.execute("select t.number, a.value_json from trials t join trial_user_attributes a "
                        "on a.trial_id = t.trial_id where a.key = 'error'").fetchall())
choices = [1, 8]  # categorical: the stored value is the choice's index
assert [n for n, _, _ in rows] == [0, 1, 2, 3], rows
for n, state, idx in rows:
    units = choices[int(idx)]
    assert (state, units) in (("COMPLETE", 8), ("FAIL", 1)), (n, state, units)
    if state == "FAIL":
        assert "BAD_CONFIG" in json.loads(errors[n]), errors[n]
fails = [n for n, s, _ in rows if s == "FAIL"]
assert fails and len(fails) < 4, ("the seed draws both choices", rows)
out = open(sys.argv[2]).read()
assert "4 trials (%d complete, %d failed)" % (4 - len(fails), len(fails)) in out, out
assert all("failed trial %d: --set accel.tree.units=1: " % n in out for n in fails), out
print("trials 0..3: %d failed (one Tree Unit, BAD_CONFIG), %d complete" % (len(fails), 4 - len(fails)))
PY
echo "ok: failed trials recorded with their errors, the study extended to 4 trials"
