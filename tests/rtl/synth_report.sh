#!/bin/sh
# scripts/synth-report on the small configurations: every block with RTL (those whose .model
# parameter offers rtl in `arborist-vp params`) is in the manifest and synthesizes with yosys,
# with at least the flip-flops of its state; a block without RTL is refused, named, exit 2.
#   synth_report.sh ARBORIST_VP BUILD_DIR SOURCE_DIR
set -u
vp=$1; build=$2; src=$3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$vp" params | awk '/\.model / && /rtl: its Verilated RTL/ { sub(/^accel\./, "", $1); sub(/\.model$/, "", $1); print $1 }' |
  sort >"$tmp/with_rtl"
python3 -c "
import json, sys
print('\n'.join(sorted(json.loads(l)['block'] for l in open(sys.argv[1]) if l.strip())))" \
  "$build/rtl/synth_blocks.jsonl" >"$tmp/manifest"
[ -s "$tmp/with_rtl" ] || fail "arborist-vp params lists no block with RTL"
cmp -s "$tmp/with_rtl" "$tmp/manifest" || {
  echo "blocks with RTL:"; cat "$tmp/with_rtl"; echo "in the synthesis manifest:"; cat "$tmp/manifest"
  fail "the synthesis manifest (rtl/CMakeLists.txt, arborist_rtl_synth) does not list every block with RTL"; }

python3 "$src/scripts/lib/synth_report.py" --build-dir "$build" --small --jobs 2 --json "$tmp/r.json" >"$tmp/r.md" ||
  { cat "$tmp/r.md"; fail "synth-report --small failed"; }
cat "$tmp/r.md"
python3 -c "
import json, sys
rows = json.load(open(sys.argv[1]))
names = sorted(r['block'] for r in rows)
want = open(sys.argv[2]).read().split()
assert names == want, (names, want)
for r in rows:
    assert r['error'] is None and r['cells'] > 0 and r['flip_flops'] > 0, r
" "$tmp/r.json" "$tmp/manifest" || fail "the report's rows are not one per block, each with cells and flip-flops"

out=$(python3 "$src/scripts/lib/synth_report.py" --build-dir "$build" --small --blocks nope 2>&1); rc=$?
[ "$rc" = 2 ] || fail "--blocks nope: exit $rc, expected 2"
echo "$out" | grep -q "nope has no RTL" || fail "--blocks nope: the message does not name it: $out"
echo "synth-report: every block with RTL synthesizes"
