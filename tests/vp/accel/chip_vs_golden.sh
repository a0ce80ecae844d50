#!/bin/sh
# chip_vs_golden.sh [checks...] ARBORIST ARBORIST_VP OUTDIR WORKLOAD SEED SAMPLES [options for both...] [-- arborist-vp options...]
# Plans the same query with a golden planner in float32 and on the virtual chip (the plan
# firmware programming ArboristAccel) and requires the same node sequence and the same cost,
# bit for bit (both JSONs print the float32 cost exactly), and the same amount of work: the
# chip's expansions and collision checks equal the golden's (summed over the iterations for
# IAFMT*/IABFMT*, whose iteration counts must match too), and for Arborist its rounds,
# splits, overrides, hibernations, reactivations, pruned trees and peak active trees too. (Neighbourhoods are not compared:
# the golden computes each node's once and keeps it, the chip re-queries what its neighbour
# cache no longer holds.) Both results are read through the schema (arborist-json, the tool
# named by $ARBORIST_JSON), which refuses a malformed one, never by matching their text.
# Checks, before the positional arguments:
#   --expect-path        the golden finds a path (so the comparison is of a real path)
#   --cycles-differ      the arborist-vp options must move cycles: the chip also runs without
#                        them, and the two cycle counts must differ (a knob that is ignored fails)
#   --cycles-same        the arborist-vp options must not move cycles: the chip also runs
#                        without them, and the two cycle counts must be equal
#   --counter-positive C the chip's counter C (e.g. accel.tree.spill_pushes) is above zero
#   --chip-base OPT      an arborist-vp option both chip runs take, the baseline of --cycles-differ
#                        and --cycles-same too (e.g. --preset=arborist-accel); repeatable
#   --planner P          the planner on both sides (fmt, the default, arborist, bfmt, iafmt or
#                        iabfmt); the options for both (before --) carry its flags (--max-trees,
#                        --beta, --split, --iterations, ...). IAFMT*/IABFMT*: also the iterations
#                        run and the iteration the path comes from
set -u
expect_path=0; cycles_differ=0; cycles_same=0; positive=""; planner=fmt; chip_base=
while :; do
  case "${1:-}" in
    --expect-path) expect_path=1; shift ;;
    --cycles-differ) cycles_differ=1; shift ;;
    --cycles-same) cycles_same=1; shift ;;
    --chip-base) chip_base="$chip_base $2"; shift 2 ;;
    --counter-positive) positive="$positive $2"; shift 2 ;;
    --planner) planner=$2; shift 2 ;;
    *) break ;;
  esac
done
golden=$1; vp=$2; out=$3; wl=$4; seed=$5; n=$6; shift 6
common=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do common="$common $1"; shift; done
[ "${1:-}" = "--" ] && shift
mkdir -p "$out"
tag="$out/$wl-$seed-$n-$$"
fail() { echo "FAIL ($wl seed $seed N $n $common -- $*): $msg"; exit 1; }
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
# A field of a checked result (path, path_cost, counters.NAME, ...), empty if it has none.
get() { "$json" get "$1" "$2" 2>/dev/null; }
counter() { get "$1" "counters.$2"; }

# shellcheck disable=SC2086
"$golden" plan --workload "$wl" $common --planner "$planner" --precision float32 --seed "$seed" --samples "$n" --json "$tag.golden.json" >/dev/null || { echo "golden planner failed"; exit 1; }
# shellcheck disable=SC2086
"$vp" run --workload "$wl" $common --planner "$planner" --seed "$seed" --samples "$n" --quiet --json "$tag.chip.json" $chip_base "$@" >"$tag.chip.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then echo "arborist-vp exited with $rc"; cat "$tag.chip.log"; exit 1; fi
"$json" check "$tag.golden.json" "$tag.chip.json" >/dev/null || { echo "a result is not valid (above)"; exit 1; }
# Equal values print equal (the shortest text that reads back as the same double).
gp=$(get "$tag.golden.json" path); cp=$(get "$tag.chip.json" path)
gc=$(get "$tag.golden.json" path_cost); cc=$(get "$tag.chip.json" path_cost)
gs=$(get "$tag.golden.json" success); cs=$(get "$tag.chip.json" success)
if [ "$gp" != "$cp" ] || [ "$gc" != "$cc" ] || [ "$gs" != "$cs" ]; then
  echo "MISMATCH on $wl seed $seed N $n $common -- $*"
  echo "golden: success $gs, cost $gc"; echo "chip:   success $cs, cost $cc"; exit 1
fi
if [ $expect_path -eq 1 ] && [ "$gs" != true ]; then msg="the golden planner finds no path: choose N or the seed so that the comparison is of a path"; fail "$@"; fi

# The same work: expansions and collision checks.
ge=$(counter "$tag.golden.json" expansions); ce=$(counter "$tag.chip.json" accel.control.expansions)
gk=$(counter "$tag.golden.json" collision_checks); ck=$(counter "$tag.chip.json" accel.control.collision_checks)
if [ -z "$ge" ] || [ "$ge" != "$ce" ] || [ "$gk" != "$ck" ]; then
  msg="different work: golden expansions $ge, collision checks $gk; chip $ce, $ck"; fail "$@"
fi

if [ "$planner" = arborist ]; then
  for pair in rounds:accel.manager.rounds splits:accel.manager.splits overrides:accel.manager.overrides \
              hibernations:accel.manager.hibernations reactivations:accel.manager.reactivations \
              trees_pruned:accel.manager.trees_pruned max_trees_active:accel.manager.peak_active_trees; do
    g=$(counter "$tag.golden.json" "${pair%%:*}"); c=$(counter "$tag.chip.json" "${pair#*:}")
    if [ -z "$g" ] || [ "$g" != "$c" ]; then msg="different ${pair%%:*}: golden $g, chip ${c:-missing}"; fail "$@"; fi
  done
  arb="; rounds $(counter "$tag.golden.json" rounds), splits $(counter "$tag.golden.json" splits), overrides $(counter "$tag.golden.json" overrides)"
elif [ "$planner" = iafmt ] || [ "$planner" = iabfmt ]; then
  # The iterations run and the one the path was found in (the golden's top-level path_iteration).
  g=$(counter "$tag.golden.json" iterations); c=$(counter "$tag.chip.json" accel.informed.iterations)
  if [ -z "$g" ] || [ "$g" != "$c" ]; then msg="different iterations: golden $g, chip ${c:-missing}"; fail "$@"; fi
  g=$(get "$tag.golden.json" path_iteration); c=$(counter "$tag.chip.json" accel.informed.path_iteration)
  if [ -z "$g" ] || [ "$g" != "$c" ]; then msg="different path_iteration: golden $g, chip ${c:-missing}"; fail "$@"; fi
  arb="; iterations $(counter "$tag.golden.json" iterations), path from iteration $g"
else
  arb=""
fi

for c in $positive; do
  v=$(counter "$tag.chip.json" "$c")
  if [ -z "$v" ] || [ "$v" -eq 0 ]; then msg="counter $c is ${v:-missing}, expected above zero"; fail "$@"; fi
done

cyc=$(get "$tag.chip.json" cycles)
if [ $cycles_differ -eq 1 ] || [ $cycles_same -eq 1 ]; then
  # shellcheck disable=SC2086
  "$vp" run --workload "$wl" $common --planner "$planner" --seed "$seed" --samples "$n" --quiet --json "$tag.base.json" $chip_base >"$tag.base.log" 2>&1 || { echo "baseline run failed"; cat "$tag.base.log"; exit 1; }
  base=$(get "$tag.base.json" cycles)
  if [ $cycles_differ -eq 1 ] && [ "$base" = "$cyc" ]; then msg="cycles $cyc equal the defaults' $base: the options changed nothing"; fail "$@"; fi
  if [ $cycles_same -eq 1 ] && [ "$base" != "$cyc" ]; then msg="cycles $cyc differ from the defaults' $base"; fail "$@"; fi
  cyc="$cyc (defaults: $base)"
fi
echo "equal: $planner $wl seed $seed N $n $common success $gs, cost $gc, $ge expansions$arb, cycles $cyc -- $*"
rm -f "$tag".*
