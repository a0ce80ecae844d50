#!/usr/bin/env bash
# same_json.sh DIR cmd args...: runs cmd twice with --json, and compares the two results
# byte for byte after removing the wall-clock timing line (one line: docs/results.md); the
# result is read through the schema (arborist-json, $ARBORIST_JSON).
set -u
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
dir="$1"; shift
mkdir -p "$dir"
"$@" --json "$dir/a.json" >/dev/null || exit 1
"$@" --json "$dir/b.json" >/dev/null || exit 1
grep -v '"timing_ms"' "$dir/a.json" > "$dir/a.stripped"
grep -v '"timing_ms"' "$dir/b.json" > "$dir/b.stripped"
[ "$("$json" get "$dir/a.json" success)" = true ] || { echo "FAIL: no path"; exit 1; }
cmp "$dir/a.stripped" "$dir/b.stripped" && echo "ok: identical results"
