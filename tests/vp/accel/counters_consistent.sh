#!/bin/sh
# counters_consistent.sh ARBORIST_VP OUTDIR [arborist-vp run options...]
# One Arborist run on the chip; its JSON counters (the DMA snapshot, in counter-window order)
# must hold the per-tree and derived counters and agree with the block counters: one
# accel.manager.tree<k> group per created tree, whose expansions, splits, overrides,
# overridden, hibernations, reactivations and pruned sum to the Manager's totals;
# avg_active_trees_milli = round(1000 * active_trees_sum / rounds); each Tree Unit's
# utilisation_ppm = floor(busy_cycles * 10^6 / cycles) and the total the units' mean.
set -u
vp=$1; out=$2; shift 2
mkdir -p "$out"
js="$out/counters-$$.json"
"$vp" run "$@" --quiet --json "$js" >"$js.log" 2>&1 || { echo "arborist-vp failed:"; cat "$js.log"; exit 1; }
# "name": value pairs of the counters object, one a line.
sed -n '/"counters"/,$p' "$js" | tr ',{}' '\n\n\n' | sed -n 's/^ *"\([^"]*\)": \([0-9][0-9]*\) *$/\1 \2/p' >"$js.txt"
awk '
  { v[$1] = $2; n[$1]++; if (n[$1] > 1) { print "FAIL: counter " $1 " listed twice"; bad = 1 } }
  $1 ~ /^accel\.manager\.tree[0-9]+\./ {
    split($1, p, "."); t = p[3]; f = p[4]; sum[f] += $2
    if (!(t in seen)) { seen[t] = 1; trees++; if (substr(t, 5) + 0 != trees - 1) { print "FAIL: tree groups out of order at " t; bad = 1 } }
  }
  $1 ~ /^accel\.tree\.unit[0-9]+\.busy_cycles$/ { units++; busy += $2 }
  END {
    m = "accel.manager."
    if (!((m "rounds") in v)) { print "FAIL: no manager counters"; exit 1 }
    if (v[m "rounds"] == 0 || trees < 2) { print "FAIL: the run made " trees " trees in " v[m "rounds"] " rounds: choose one that splits"; exit 1 }
    if (trees != v[m "trees_created"]) { print "FAIL: " trees " tree groups, trees_created " v[m "trees_created"]; bad = 1 }
    split("expansions:expansions splits:splits overrides:overrides overridden:overrides hibernations:hibernations reactivations:reactivations pruned:trees_pruned", pairs, " ")
    for (i in pairs) {
      split(pairs[i], q, ":")
      if (sum[q[1]] != v[m q[2]]) { print "FAIL: tree<k>." q[1] " sum to " sum[q[1]] ", " m q[2] " is " v[m q[2]]; bad = 1 }
    }
    avg = int((v[m "active_trees_sum"] * 1000 + int(v[m "rounds"] / 2)) / v[m "rounds"])
    if (v[m "avg_active_trees_milli"] != avg) { print "FAIL: avg_active_trees_milli " v[m "avg_active_trees_milli"] ", expected " avg; bad = 1 }
    cyc = v["accel.cycles"]
    if (units < 2 || cyc == 0) { print "FAIL: " units " Tree Units, " cyc " cycles"; exit 1 }
    for (u = 0; u < units; u++) {
      k = "accel.tree.unit" u
      want = int(v[k ".busy_cycles"] * 1000000 / cyc)
      if (!((k ".utilisation_ppm") in v) || v[k ".utilisation_ppm"] != want || want > 1000000) {
        print "FAIL: " k ".utilisation_ppm " v[k ".utilisation_ppm"] ", expected " want; bad = 1
      }
    }
    want = int(busy * 1000000 / (units * cyc))
    if (v["accel.tree.utilisation_ppm"] != want) { print "FAIL: accel.tree.utilisation_ppm " v["accel.tree.utilisation_ppm"] ", expected " want; bad = 1 }
    if (bad) exit 1
    printf "ok: %d trees, per-tree counters sum to the totals (%d expansions, %d splits, %d overrides), average %.3f active trees, Tree Units %.4f%% busy\n",
           trees, v[m "expansions"], v[m "splits"], v[m "overrides"], avg / 1000, v["accel.tree.utilisation_ppm"] / 10000
  }' "$js.txt" || exit 1
rm -f "$js" "$js.log" "$js.txt"
