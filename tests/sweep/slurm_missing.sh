#!/usr/bin/env bash
# slurm_missing.sh VP GRID DIR: --backend slurm without Slurm's commands on PATH is a clear error
# (exit 3) and runs nothing, never a silent local run.
set -u
vp="$1"; grid="$2"; dir="$3"
rm -rf "$dir"; mkdir -p "$dir/bin"
ln -s "$(python3 -c "import sys; print(sys.executable)")" "$dir/bin/python3"
out="$(env PATH="$dir/bin" "$vp" sweep "$grid" --store "$dir/store" --backend slurm --jobs 4 2>&1)"; rc=$?
printf '%s\n' "$out"
[ $rc = 3 ] || { echo "FAIL: exit code $rc, expected 3"; exit 1; }
printf '%s\n' "$out" | grep -q "backend slurm: sbatch, squeue, scontrol not found on PATH" || { echo "FAIL: message"; exit 1; }
[ ! -s "$dir/store/results.jsonl" ] || { echo "FAIL: points ran"; exit 1; }
echo "ok: no Slurm, exit 3, nothing run"
