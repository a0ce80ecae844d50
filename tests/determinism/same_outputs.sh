#!/usr/bin/env bash
# same_outputs.sh DIR CMD_A... ::: CMD_B...: runs both commands (each may start with env
# VAR=VALUE ...), @OUT@ in them being DIR/a and DIR/b, and passes when both exit with 0, wrote
# the same files, at least one JSON result with success true (read through the schema by
# arborist-json, $ARBORIST_JSON), and every file is byte-identical to its twin once the
# wall-clock line ("timing_ms", one line: docs/results.md) is left out; so is the provenance line
# when ARBORIST_SAME_SKIP_PROVENANCE=1 (two builds: their commit and firmware ELF may differ).
set -u
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
dir="$1"; shift
a=(); b=(); side=a
for x in "$@"; do
  if [ "$x" = ":::" ]; then side=b; continue; fi
  if [ $side = a ]; then a+=("${x//@OUT@/$dir/a}"); else b+=("${x//@OUT@/$dir/b}"); fi
done
[ ${#b[@]} -gt 0 ] || { echo "same_outputs.sh: no ::: between the two commands" >&2; exit 2; }
rm -rf "$dir/a" "$dir/b" && mkdir -p "$dir/a" "$dir/b" || exit 1
"${a[@]}" > "$dir/a.stdout" 2>&1 || { cat "$dir/a.stdout"; echo "FAIL: the first command"; exit 1; }
"${b[@]}" > "$dir/b.stdout" 2>&1 || { cat "$dir/b.stdout"; echo "FAIL: the second command"; exit 1; }
la=$(cd "$dir/a" && ls -A); lb=$(cd "$dir/b" && ls -A)
[ -n "$la" ] && [ "$la" = "$lb" ] || { echo "FAIL: outputs '$la' and '$lb'"; exit 1; }
path=no
for f in "$dir"/a/*.json; do [ "$("$json" get "$f" success)" = true ] && path=yes; done
[ $path = yes ] || { echo "FAIL: no JSON with a path"; exit 1; }
skip='"timing_ms"'
[ "${ARBORIST_SAME_SKIP_PROVENANCE:-0}" = 1 ] && skip='"timing_ms"\|^  "provenance": {'
for f in $la; do
  if ! cmp <(grep -v "$skip" "$dir/a/$f") <(grep -v "$skip" "$dir/b/$f"); then
    echo "FAIL: $f differs"; diff <(grep -v "$skip" "$dir/a/$f") <(grep -v "$skip" "$dir/b/$f") | head -10
    exit 1
  fi
done
echo "ok: $(echo $la | wc -w) identical files: $la"
