#!/bin/sh
# chip_vs_golden.sh ARBORIST ARBORIST_VP OUTDIR WORKLOAD SEED SAMPLES [options for both...] [-- arborist-vp options...]
# Plans the same query with the golden FMT* in float32 and on the virtual chip (the plan
# firmware programming ArboristAccel) and requires the same node sequence and the same cost,
# bit for bit (both JSONs print the float32 cost exactly).
set -u
golden=$1; vp=$2; out=$3; wl=$4; seed=$5; n=$6; shift 6
common=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do common="$common $1"; shift; done
[ "${1:-}" = "--" ] && shift
mkdir -p "$out"
tag="$out/$wl-$seed-$n-$$"
# shellcheck disable=SC2086
"$golden" plan --workload "$wl" $common --planner fmt --precision float32 --seed "$seed" --samples "$n" --json "$tag.golden.json" >/dev/null || { echo "golden planner failed"; exit 1; }
# shellcheck disable=SC2086
"$vp" run --workload "$wl" $common --seed "$seed" --samples "$n" --quiet --json "$tag.chip.json" "$@" >"$tag.chip.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then echo "arborist-vp exited with $rc"; cat "$tag.chip.log"; exit 1; fi
gp=$(grep -o '"path": \[[^]]*\]' "$tag.golden.json"); cp=$(grep -o '"path": \[[^]]*\]' "$tag.chip.json")
gc=$(grep -o '"path_cost": [^,]*' "$tag.golden.json"); cc=$(grep -o '"path_cost": [^,]*' "$tag.chip.json")
gs=$(grep -o '"success": [a-z]*' "$tag.golden.json"); cs=$(grep -o '"success": [a-z]*' "$tag.chip.json")
if [ "$gp" != "$cp" ] || [ "$gc" != "$cc" ] || [ "$gs" != "$cs" ]; then
  echo "MISMATCH on $wl seed $seed N $n $common -- $*"; echo "golden: $gs $gc"; echo "chip:   $cs $cc"; exit 1
fi
cyc=$(grep -o '"cycles": [0-9]*' "$tag.chip.json" | head -1)
echo "equal: $wl seed $seed N $n $common $gs $gc $cyc -- $*"
rm -f "$tag".*
