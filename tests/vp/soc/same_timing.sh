#!/usr/bin/env bash
# same_timing.sh VP TARGET SETTINGS...: runs the firmware once per setting (each a list of --set
# arguments separated by spaces) and passes when every run ends with the same exit code and the
# same instructions, cycles and simulated time: speed switches (DMI, quantum) change none of it.
# TARGET is an ELF image, or (starting with --) the `arborist-vp run` arguments, split at spaces
# (e.g. "--workload 2d-city --samples 3000 --plan-flags 1").
set -u
vp="$1"; target="$2"; shift 2
if [[ "$target" == --* ]]; then read -r -a run_args <<< "$target"; else run_args=(--firmware "$target"); fi
ref=""
for setting in "$@"; do
  args=()
  for s in $setting; do args+=(--set "$s"); done
  out="$("$vp" run "${run_args[@]}" "${args[@]}" 2>&1 >/dev/null)"; rc=$?
  line="$(printf '%s\n' "$out" | grep -E '^arborist-vp: .*instructions' | sed -E 's/, host .*//; s/^arborist-vp: [^,]*, //')"
  echo "$setting -> rc $rc: $line"
  [ -n "$line" ] || { echo "FAIL: no summary line"; printf '%s\n' "$out"; exit 1; }
  if [ -z "$ref" ]; then ref="$rc $line"; elif [ "$ref" != "$rc $line" ]; then echo "FAIL: differs from the first run ($ref)"; exit 1; fi
done
echo "ok: identical timing in every setting"
