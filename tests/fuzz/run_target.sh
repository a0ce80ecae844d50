#!/usr/bin/env bash
# Runs one libFuzzer target: run_target.sh EXE SEEDS WORK SECONDS [libFuzzer flags...]. The seeds
# (the tree's corpus) are read, never written: new inputs go to WORK, crash inputs to
# WORK.artifacts/. Prints "fuzz <name>: N executions in S s, 0 findings" (or the finding's
# report) and exits non-zero on a finding.
set -uo pipefail
exe=$1 seeds=$2 work=$3 seconds=$4
shift 4
name=$(basename "$exe")
name=${name#fuzz_}
mkdir -p "$work" "$work.artifacts"
log="$work.log"
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
"$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=3072 -print_final_stats=1 \
  -artifact_prefix="$work.artifacts/" "$@" "$work" "$seeds" >"$log" 2>&1
rc=$?
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
if [ $rc -ne 0 ] || [ -z "$execs" ]; then
  tail -n 60 "$log"
  echo "fuzz $name: FINDING (exit $rc); the input is in $work.artifacts/, the log in $log"
  exit 1
fi
echo "fuzz $name: $execs executions in $seconds s, 0 findings"
