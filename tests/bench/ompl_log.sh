#!/bin/sh
# ompl_log.sh PLANNER_BENCH STATS OUTDIR EXPECTED_PLANNERS...
# planner_bench --ompl-log writes OMPL's benchmark log; OMPL's own ompl_benchmark_statistics
# (Debian's ompl-demos) reads it into an SQLite database, which must hold the one experiment,
# exactly the expected planners, and 3 runs of each with their times and costs.
set -eu
bench=$1; stats=$2; out=$3; shift 3
[ -x "$stats" ] || { echo "no ompl_benchmark_statistics ($stats): install ompl-demos (scripts/lib/common.sh)"; exit 1; }
rm -rf "$out" && mkdir -p "$out"
"$bench" --workload 2d-city --samples 2000 --repeat 3 --planner fmt --planner bfmt --ompl-log "$out" >"$out/bench.md"
log="$out/2d-city.traversal.log"
[ -s "$log" ] || { echo "no log $log"; exit 1; }
(cd "$out" && "$stats" "$log" -d "$out/bench.db") >"$out/stats.txt" 2>&1 || { cat "$out/stats.txt"; exit 1; }
python3 - "$out/bench.db" "$@" <<'PY'
import sqlite3, sys
db, expected = sys.argv[1], sorted(sys.argv[2:])
c = sqlite3.connect(db).cursor()
exps = c.execute("SELECT name, runcount, version FROM experiments").fetchall()
assert exps == [(exps[0][0], 3, exps[0][2])] and exps[0][0] == "2d-city.traversal", exps
assert exps[0][2].startswith("Arborist "), exps
planners = sorted(n for (n,) in c.execute("SELECT name FROM plannerConfigs"))
assert planners == expected, (planners, expected)
counts = dict(c.execute("SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                        "GROUP BY p.name").fetchall())
assert counts == {p: 3 for p in expected}, counts
bad = c.execute("SELECT COUNT(*) FROM runs WHERE time IS NULL OR time <= 0 OR solved != 1 OR best_cost IS NULL "
                "OR abs(time - build_time - search_time) > 1e-6 * time + 1e-9").fetchone()[0]
assert bad == 0, f"{bad} runs without a time, a solution or a cost"
costs = c.execute("SELECT COUNT(DISTINCT best_cost) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name = 'golden_fmt'").fetchone()[0]
assert costs == 1, "one problem, one seed: FMT*'s cost is the same in every run"
print("OMPL statistics database:", planners, counts)
PY
