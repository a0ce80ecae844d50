#!/usr/bin/env bash
# missing_features.sh SOURCE_DIR BUILD_DIR: a VP without preset arborist-accel (and the LPE and
# HQD parameters) makes scripts/reproduce exit 3 with a message that names what is missing and
# the development aid. The VP here is the real one behind a wrapper that hides those features,
# as a build from before they landed would.
set -u
src="$1"; build="$2"
fake="$(mktemp -d)"
trap 'rm -rf "$fake"' EXIT
mkdir -p "$fake/vp" "$fake/host" "$fake/workloads"
ln -s "$build/host/arborist" "$fake/host/arborist"
ln -s "$build/workloads/arborist-json" "$fake/workloads/arborist-json"
cat >"$fake/vp/arborist-vp" <<WRAP
#!/usr/bin/env bash
# arborist-vp without arborist-accel, accel.lpe.* and accel.kd.hqd.*
case "\${1:-}" in
  presets) "$build/vp/arborist-vp" "\$@" | grep -v '^arborist-accel' ;;
  params) "$build/vp/arborist-vp" "\$@" | grep -v '^accel\.lpe\.\|^accel\.kd\.hqd\.' ;;
  *) exec "$build/vp/arborist-vp" "\$@" ;;
esac
WRAP
chmod +x "$fake/vp/arborist-vp"
out="$("$src/scripts/reproduce" --no-build --build-dir "$fake" --smoke --out "$fake/out" 2>&1)"; rc=$?
printf '%s\n' "$out"
[ $rc = 3 ] || { echo "FAIL: exit code $rc, expected 3"; exit 1; }
for want in "preset arborist-accel" "--dev-substitute" "ARBORIST_REPRODUCE_DEV=1"; do
  grep -qF -- "$want" <<<"$out" || { echo "FAIL: the message does not name $want"; exit 1; }
done
echo ok
