#!/bin/sh
# vp_rtl_flag.sh ARBORIST_VP ARBORIST_JSON DIR BLOCK: `--rtl BLOCK` is `--set accel.BLOCK.model=rtl`:
# the same parameters in the provenance, and the same path, cost, cycles and counters; and
# `--rtl all` runs every block that has RTL (each BLOCK.model is rtl in its provenance).
set -u
vp=$1; json=$2; dir=$3; block=$4
rm -rf "$dir" && mkdir -p "$dir" || exit 1
q="--workload 2d-maze --samples 3000 --seed 3 --planner arborist --preset asic-tigris+pqr+toolbox --quiet"
# shellcheck disable=SC2086
"$vp" run $q --rtl "$block" --json "$dir/flag.json" || { echo "FAIL: --rtl $block failed"; exit 1; }
# shellcheck disable=SC2086
"$vp" run $q --set "accel.$block.model=rtl" --json "$dir/set.json" || { echo "FAIL: --set failed"; exit 1; }
# shellcheck disable=SC2086
"$vp" run $q --rtl all --json "$dir/all.json" || { echo "FAIL: --rtl all failed"; exit 1; }
rc=0
for f in provenance.platform.params path path_cost cycles counters; do
  a=$("$json" get "$dir/flag.json" "$f") || { echo "FAIL: $f unreadable (--rtl)"; exit 1; }
  b=$("$json" get "$dir/set.json" "$f") || { echo "FAIL: $f unreadable (--set)"; exit 1; }
  [ "$a" = "$b" ] || { echo "FAIL: $f differs between --rtl $block and --set accel.$block.model=rtl"; rc=1; }
done
"$json" get "$dir/flag.json" provenance.platform.params | grep -q "\"accel.$block.model\": *\"rtl\"" ||
  { echo "FAIL: --rtl $block did not set accel.$block.model=rtl"; rc=1; }
"$json" get "$dir/all.json" provenance.platform.params | grep -q "\"accel.$block.model\": *\"rtl\"" ||
  { echo "FAIL: --rtl all did not set accel.$block.model=rtl"; rc=1; }
[ "$rc" = 0 ] && echo "ok: --rtl $block = --set accel.$block.model=rtl (cycles $("$json" get "$dir/flag.json" cycles));" \
  "--rtl all includes it"
exit $rc
