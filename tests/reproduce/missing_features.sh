#!/usr/bin/env bash
# missing_features.sh SOURCE_DIR BUILD_DIR: a VP without preset arborist-accel makes
# scripts/reproduce exit 3 with a message that names what is missing and the development aid.
# Skipped (exit 77) once the VP has the preset.
set -u
src="$1"; build="$2"
"$build/vp/arborist-vp" presets | grep -q '^arborist-accel:' && { echo "the VP has arborist-accel: skipped"; exit 77; }
out="$("$src/scripts/reproduce" --no-build --build-dir "$build" --smoke --out "$(mktemp -d)" 2>&1)"; rc=$?
printf '%s\n' "$out"
[ $rc = 3 ] || { echo "FAIL: exit code $rc, expected 3"; exit 1; }
for want in "preset arborist-accel" "--dev-substitute" "ARBORIST_REPRODUCE_DEV=1"; do
  grep -qF -- "$want" <<<"$out" || { echo "FAIL: the message does not name $want"; exit 1; }
done
echo ok
