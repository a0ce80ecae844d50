#!/usr/bin/env bash
# smoke.sh SOURCE_DIR BUILD_DIR OUT [MODE]: runs scripts/reproduce (MODE: --smoke, or "default")
# into a fresh folder and checks the report (check_report.py): its structure, the paper's values
# copied from the data file, a cause on each row outside its band, the chip's paths equal to the
# golden planners' (recomputed from the stores). --smoke runs twice, into two folders, and the
# two must give the same report.csv, figures and equality table but the wall-clock rows. A VP without preset arborist-accel runs with the
# development aid (--dev-substitute), and the report must then carry the DEV banner.
set -u
src="$1"; build="$2"; out="$3"; mode="${4:---smoke}"
[ "$mode" = default ] && mode=""
dev=()
"$build/vp/arborist-vp" presets | grep -q '^arborist-accel:' || dev=(--dev-substitute)
rm -rf "$out" && mkdir -p "$out"
runs="a b"
[ -z "$mode" ] && runs="a"
for run in $runs; do
  "$src/scripts/reproduce" --no-build --build-dir "$build" --out "$out/$run" $mode ${dev[@]+"${dev[@]}"} \
    > "$out/$run.log" 2>&1
  rc=$?
  [ $rc = 0 ] || { echo "FAIL: scripts/reproduce (run $run) exited $rc"; tail -n 30 "$out/$run.log"; exit 1; }
done
python3 "$src/tests/reproduce/check_report.py" "$out/a" "$src/scripts/lib/reproduce/paper_values.csv" \
  ${dev[@]+--dev} $([ -d "$out/b" ] && echo --same-as "$out/b")
