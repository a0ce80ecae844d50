#!/bin/sh
# list_storage_sweep.sh ARBORIST_VP ARBORIST_JSON OUTDIR WORKLOAD SAMPLES PRESET KNOB...
# Runs the same query with the list and valid-query storage shrinking, from far larger than
# any list to one entry, each KNOB a capacity list "L:V" (accel.pqr.list_fifo.entries and
# accel.pqr.valid_fifo.entries, largest first). The results must be identical (success, path,
# cost) and the cycles must not decrease as the storage shrinks.
set -u
vp=$1; aj=$2; out=$3; wl=$4; n=$5; preset=$6; shift 6
mkdir -p "$out" || exit 1
prev=""; prev_cycles=""; ref=""
for knob in "$@"; do
  l=${knob%%:*}; v=${knob##*:}
  j="$out/sweep.$wl.$preset.$l.$v.json"
  "$vp" run --workload "$wl" --samples "$n" --seed 3 --preset "$preset" --quiet --json "$j" \
    --set accel.pqr.list_fifo.entries="$l" --set accel.pqr.valid_fifo.entries="$v" >/dev/null || {
    echo "FAIL: run with list $l, valid $v"; exit 1; }
  res="$("$aj" get "$j" success) $("$aj" get "$j" path_cost) $("$aj" get "$j" path)"
  cycles=$("$aj" get "$j" cycles)
  echo "list $l valid $v: cycles $cycles"
  if [ -z "$ref" ]; then ref=$res; first_cycles=$cycles; else
    [ "$res" = "$ref" ] || { echo "FAIL: list $l valid $v changed the result"; exit 1; }
    [ "$cycles" -ge "$prev_cycles" ] || {
      echo "FAIL: cycles fell from $prev_cycles ($prev) to $cycles (list $l valid $v)"; exit 1; }
  fi
  prev="list $l valid $v"; prev_cycles=$cycles
done
# The smallest storage must cost something, or the sweep tests nothing.
[ "$cycles" -gt "$first_cycles" ] || { echo "FAIL: one entry of storage cost no cycles ($cycles)"; exit 1; }
echo PASS
