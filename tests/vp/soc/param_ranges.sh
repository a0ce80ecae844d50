#!/bin/sh
# param_ranges.sh ARBORIST_VP
# Every accelerator parameter's range is the one `arborist-vp params` lists: each integer
# parameter set to the low end of its listed range is not refused by a check of its own with
# another range ("out of range (LO..HI)"), and each parameter the model reads as a count has a
# range listed at all. (A value the listing allows may still break a block's consistency rule,
# which names the block's parameters: that is not a range.)
set -u
vp=$1
list=$("$vp" params) || { echo "arborist-vp params failed"; exit 1; }
fail=0; n=0
for name in $(printf '%s\n' "$list" | awk '$1 ~ /^accel\./ && $3 !~ /^\[(bool|text)\]$/ && $4 !~ /\.\./ { print $1 }'); do
  echo "FAIL: $name lists no range"; fail=1
done
for pair in $(printf '%s\n' "$list" | awk '$1 ~ /^accel\./ && $4 ~ /^[0-9]+\.\.[0-9]+\]$/ { sub(/\.\..*/, "", $4); print $1 "=" $4 }'); do
  n=$((n + 1))
  out=$("$vp" run --workload 2d-maze --samples 50 --max-time 1us --set "$pair" 2>&1)
  if printf '%s\n' "$out" | grep -q 'out of range ('; then
    echo "FAIL: --set $pair is in the listed range but refused with another one:"
    printf '%s\n' "$out" | grep 'out of range ('
    fail=1
  fi
done
[ $n -gt 50 ] || { echo "FAIL: only $n integer accelerator parameters found in the listing"; exit 1; }
[ $fail -eq 0 ] || exit 1
echo "ok: $n integer accelerator parameters, each accepted at the low end of its listed range"
