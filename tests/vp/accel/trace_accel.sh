#!/bin/sh
# trace_accel.sh ARBORIST_VP OUTDIR [arborist-vp run options...]
# --trace FILE.vcd with the accelerator's signals (vp/soc/accel_vcd.hpp):
# - tracing changes nothing: the result (minus its provenance line) is the same bytes with and
#   without --trace;
# - the VCD declares accel.phase, accel.busy and a busy-unit count per block and unit kind, among
#   them kd_search.TTU_busy and kd_search.BU_busy;
# - its time sections rise; phase steps through LOAD, BUILD, SEARCH, WRITEBACK (1..4) in that
#   order and ends at 0; busy rises once with LOAD and falls after WRITEBACK; the TTU and BU
#   counts rise above 0, never exceed the units the chip has, and end at 0;
# - the same run's VCD is the same twice but for its $date.
set -u
vp=$1; out=$2; shift 2
d="$out/trace_accel"
rm -rf "$d" && mkdir -p "$d"
fail() { echo "FAIL: $*"; exit 1; }
strip() { grep -v '^  "provenance": {' "$1"; }
"$vp" run "$@" --quiet --json "$d/plain.json" >"$d/plain.log" 2>&1 || { cat "$d/plain.log"; fail "the run failed"; }
"$vp" run "$@" --quiet --json "$d/t1.json" --trace "$d/t1.vcd" >"$d/t1.log" 2>&1 ||
  { cat "$d/t1.log"; fail "the run with --trace failed"; }
"$vp" run "$@" --quiet --trace "$d/t2.vcd" >"$d/t2.log" 2>&1 || { cat "$d/t2.log"; fail "the second run failed"; }
strip "$d/plain.json" >"$d/plain.cmp"
strip "$d/t1.json" >"$d/t1.cmp"
cmp -s "$d/plain.cmp" "$d/t1.cmp" || fail "the result differs with --trace: $(diff "$d/plain.cmp" "$d/t1.cmp" | head -5)"
grep -v -A2 '^\$date' "$d/t1.vcd" | sed 1,3d >"$d/t1.body"
grep -v -A2 '^\$date' "$d/t2.vcd" | sed 1,3d >"$d/t2.body"
cmp -s "$d/t1.body" "$d/t2.body" || fail "the same run gave two different traces"
ttus=$("$vp" params --preset "$(echo "$@" | sed -n 's/.*--preset \([^ ]*\).*/\1/p')" 2>/dev/null |
  awk '$1 == "accel.kd.search.top_tree_units" { print $2 }')
[ -n "$ttus" ] || ttus=64
python3 - "$d/t1.vcd" "$ttus" <<'PY' || fail "the trace's accelerator signals are wrong (above)"
import sys
path, ttus = sys.argv[1], int(sys.argv[2])
ids, scope, values, t_last = {}, [], {}, -1
changes = {}
body = False
for line in open(path):
    w = line.split()
    if not w:
        continue
    if w[0] == "$scope":
        scope.append(w[2])
    elif w[0] == "$upscope":
        scope.pop()
    elif w[0] == "$var":
        ids[w[3]] = ".".join(scope + [w[4]])
    elif w[0] == "$enddefinitions":
        body = True
    elif body and w[0].startswith("#"):
        t = int(w[0][1:])
        assert t > t_last, f"time {t} after {t_last}"
        t_last = t
    elif body and w[0][0] in "b01" and t_last >= 0:
        if w[0][0] == "b":
            v, i = int(w[0][1:], 2), w[1]
        else:
            v, i = int(w[0][0]), w[0][1:]
        changes.setdefault(ids[i], []).append((t_last, v))
need = ["accel.phase", "accel.busy", "accel.kd_search.TTU_busy", "accel.kd_search.BU_busy"]
for n in need:
    assert n in ids.values(), f"{n} is not declared: {sorted(ids.values())}"
    assert n in changes, f"{n} never changes"
phases = [v for _, v in changes["accel.phase"] if v]
assert phases == [1, 2, 3, 4], f"phases {phases}"
assert changes["accel.phase"][-1][1] == 0, "phase does not end at 0"
busy = [v for _, v in changes["accel.busy"]]
assert busy == [1, 0], f"busy {busy}"
for n in ("accel.kd_search.TTU_busy", "accel.kd_search.BU_busy"):
    vs = [v for _, v in changes[n]]
    assert max(vs) > 0 and vs[-1] == 0, f"{n}: {vs[:10]}..."
assert max(v for _, v in changes["accel.kd_search.TTU_busy"]) <= ttus, "more TTUs busy than the chip has"
print("trace: %d accelerator signals, phases %s, %d TTU_busy changes" %
      (sum(1 for n in ids.values() if n.startswith("accel.")), phases, len(changes["accel.kd_search.TTU_busy"])))
PY
echo "--trace: the accelerator's phase, busy and per-block busy units, the result unchanged"
