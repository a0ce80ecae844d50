#!/bin/sh
# timing_golden.sh ARBORIST_VP OUTDIR NAME [arborist-vp run options...]
# A golden-output test of the chip's timing: the whole JSON of one run (path, cycles, the build
# and search split, every block's counters) must equal tests/vp/accel/timing_golden/NAME.json
# byte for byte. The model computes it every time; the file only records what it computed when
# the timing was last changed on purpose. A change that moves cycles or counters shows here.
# When it was meant (a microarchitecture change, a new parameter default), regenerate with
#   ARBORIST_UPDATE_GOLDEN=1 ctest -R chip.timing_golden
# and commit the new files with the change that explains them. The provenance line (the build's
# commit, the inputs' hashes: docs/results.md) is left out of both: it is not timing, and a new
# commit must not fail the test. Only 2D and 3D workloads: their
# arithmetic is IEEE float and integer throughout (the arms' forward kinematics call libm's
# sin and cos, whose last bit may differ between machines).
set -u
vp=$1; out=$2; name=$3; shift 3
golden="$(dirname "$0")/timing_golden/$name.json"
mkdir -p "$out"
got="$out/timing-$name.json"
"$vp" run "$@" --quiet --json "$got.full" >"$got.log" 2>&1 || { echo "arborist-vp failed:"; cat "$got.log"; exit 1; }
grep -q '^  "provenance": {' "$got.full" || { echo "no provenance line in $got.full"; exit 1; }
grep -v '^  "provenance": {' "$got.full" >"$got"
if [ "${ARBORIST_UPDATE_GOLDEN:-0}" = 1 ]; then
  cp "$got" "$golden" && echo "updated $golden" && exit 0
fi
[ -f "$golden" ] || { echo "no golden file $golden (ARBORIST_UPDATE_GOLDEN=1 writes it)"; exit 1; }
if ! cmp -s "$got" "$golden"; then
  echo "timing differs from $golden (first differences, one JSON item a line; ARBORIST_UPDATE_GOLDEN=1 if meant):"
  tr ',' '\n' <"$golden" >"$got.want"
  tr ',' '\n' <"$got" >"$got.items"
  diff "$got.want" "$got.items" | head -20
  exit 1
fi
echo "same as $golden: $(grep -o '"cycles": [0-9]*' "$got" | head -1)"
