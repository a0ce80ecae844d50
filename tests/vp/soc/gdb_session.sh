#!/usr/bin/env bash
# gdb_session.sh VP ELF: starts the VP with --gdb on a free loopback port and drives a session
# with gdb-multiarch in batch mode: connect, break at main, continue, read a register, step,
# kill. Passes when gdb stops in main, reads pc there, steps, and the VP ends after the kill
# with exit code 7 and the JSON outcome "killed".
set -u
vp="$1"; elf="$2"
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
dir="$(mktemp -d)"; trap 'rm -rf "$dir"; kill "$vpid" 2>/dev/null' EXIT
# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
start_vp_gdb 60 --firmware "$elf" --json "$dir/run.json"
timeout -k 2 40 gdb-multiarch -nx -batch \
  -ex 'set architecture riscv:rv32' -ex "target remote 127.0.0.1:$port" \
  -ex 'break main' -ex 'continue' -ex 'info registers pc' -ex 'stepi' -ex 'info registers pc' -ex 'kill' \
  "$elf" >"$dir/gdb.out" 2>&1
cat "$dir/gdb.out"
wait "$vpid"; vprc=$?
echo "VP exit code $vprc"; cat "$dir/vp.err"
grep -q "Breakpoint 1, main" "$dir/gdb.out" || grep -qE "Breakpoint 1, .*main" "$dir/gdb.out" || { echo "FAIL: no stop at main"; exit 1; }
[ "$(grep -cE '^pc +0x' "$dir/gdb.out")" -ge 2 ] || { echo "FAIL: pc not read twice"; exit 1; }
pcs="$(grep -E '^pc +0x' "$dir/gdb.out" | awk '{print $2}' | sort -u | wc -l)"
[ "$pcs" -ge 2 ] || { echo "FAIL: stepi did not move pc"; exit 1; }
[ "$vprc" -ne 124 ] || { echo "FAIL: the VP did not end after kill"; exit 1; }
[ "$vprc" -eq 7 ] || { echo "FAIL: the VP's exit code after a kill is $vprc, not 7"; exit 1; }
[ "$("$json" get "$dir/run.json" outcome)" = killed ] || { echo "FAIL: the JSON outcome is not killed"; exit 1; }
[ "$("$json" get "$dir/run.json" exit_code)" = 7 ] || { echo "FAIL: the JSON exit_code is not 7"; exit 1; }
grep -q "killed by the debugger" "$dir/vp.err" || { echo "FAIL: no message about the kill"; exit 1; }
echo "ok: gdb session"
