#!/usr/bin/env bash
# same_timing.sh VP ELF SETTINGS...: runs the firmware once per setting (each a list of --set
# arguments separated by spaces) and passes when every run ends with the same exit code and the
# same instructions, cycles and simulated time: speed switches (DMI, quantum) change none of it.
set -u
vp="$1"; elf="$2"; shift 2
ref=""
for setting in "$@"; do
  args=()
  for s in $setting; do args+=(--set "$s"); done
  out="$("$vp" run --firmware "$elf" "${args[@]}" 2>&1 >/dev/null)"; rc=$?
  line="$(printf '%s\n' "$out" | grep -E '^arborist-vp: .*instructions' | sed -E 's/, host .*//; s/^arborist-vp: [^,]*, //')"
  echo "$setting -> rc $rc: $line"
  [ -n "$line" ] || { echo "FAIL: no summary line"; printf '%s\n' "$out"; exit 1; }
  if [ -z "$ref" ]; then ref="$rc $line"; elif [ "$ref" != "$rc $line" ]; then echo "FAIL: differs from the first run ($ref)"; exit 1; fi
done
echo "ok: identical timing in every setting"
