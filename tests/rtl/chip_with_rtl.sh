#!/bin/sh
# chip_with_rtl.sh ARBORIST_VP ARBORIST_JSON WORKLOAD BLOCK[,BLOCK...]|all [FLAGS]: plans the
# workload with Arborist on the Toolbox preset twice, all-TLM and with the blocks' RTL swapped
# in (accel.<block>.model=rtl; all: --rtl all, every block that has RTL), and requires the same
# path, cost, cycles and counters. Results are read through the schema (arborist-json), never
# by matching their text. FLAGS (one word list, e.g. "--split histogram --map FILE") go to both
# runs. The query (seed 1) must find a path. ARBORIST_CHIP_PLANNER, when set, is the planner
# instead of Arborist; ARBORIST_CHIP_NONZERO, a list of counters (accel.lpe.rob.issued ...) the
# RTL run must have made non-zero (the block ran).
set -u
vp=$1; json=$2; wl=$3; blocks=$4; flags=${5:-}
case "$wl" in 5d-*) n=1500 ;; 7d-*) n=600 ;; *) n=3000 ;; esac
case " $flags " in *" --samples "*) samples="" ;; *) samples="--samples $n" ;; esac  # FLAGS may set N
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
q="--workload $wl $samples --seed 1 --planner ${ARBORIST_CHIP_PLANNER:-arborist} --preset asic-tigris+pqr+toolbox --quiet $flags"
sets=""
if [ "$blocks" = all ]; then
  sets="--rtl all"
else
  for b in $(echo "$blocks" | tr ',' ' '); do sets="$sets --set accel.$b.model=rtl"; done
fi
# shellcheck disable=SC2086
"$vp" run $q --json "$tmp/tlm.json" >/dev/null || { echo "FAIL: the all-TLM chip failed on $wl"; exit 1; }
# shellcheck disable=SC2086
"$vp" run $q $sets --json "$tmp/rtl.json" >/dev/null || { echo "FAIL: the chip with RTL ($blocks) failed on $wl"; exit 1; }
# A run that finds no path exercises little of the blocks: the query must reach the goal.
[ "$("$json" get "$tmp/tlm.json" path_cost)" != null ] || { echo "FAIL: $wl: the all-TLM chip found no path"; exit 1; }
rc=0
for f in path path_cost cycles counters; do
  a=$("$json" get "$tmp/tlm.json" "$f") || { echo "FAIL: $f unreadable (TLM)"; exit 1; }
  b=$("$json" get "$tmp/rtl.json" "$f") || { echo "FAIL: $f unreadable (RTL)"; exit 1; }
  if [ "$a" != "$b" ]; then
    echo "FAIL: $wl: $f differs with the RTL of $blocks"
    rc=1
  fi
done
for c in ${ARBORIST_CHIP_NONZERO:-}; do
  v=$("$json" get "$tmp/rtl.json" "counters.$c") || { echo "FAIL: counter $c unreadable"; exit 1; }
  [ "$v" -gt 0 ] || { echo "FAIL: $wl: $c is $v: the RTL of $blocks was not exercised"; rc=1; }
  echo "$wl: $c = $v"
done
[ "$rc" = 0 ] && echo "$wl, RTL of $blocks: path, cost $("$json" get "$tmp/rtl.json" path_cost), cycles $("$json" get "$tmp/rtl.json" cycles) and counters equal the all-TLM chip's"
exit $rc
