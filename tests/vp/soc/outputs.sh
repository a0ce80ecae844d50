#!/usr/bin/env bash
# outputs.sh VP DIR HELLO.elf: outputs are checked before any work and appear only complete.
# A refused run (a bad ELF, a bad sample file) leaves no UART file; --trace and --json into a
# missing folder are refused before the firmware runs; a finished run leaves its files and no
# temporary ones.
set -u
vp="$1"; dir="$2"; hello="$3"
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
"$vp" run --firmware /no/such.elf --set platform.uart.output="$dir/u1.txt" 2>/dev/null; rc=$?
[ $rc = 2 ] || fail "bad ELF: exit $rc"
[ -e "$dir/u1.txt" ] && fail "the UART file was created before the bad ELF was refused"
"$vp" run --workload 2d-city --samples-in /no/such/samples --set platform.uart.output="$dir/u2.txt" 2>/dev/null; rc=$?
[ $rc = 2 ] || fail "bad sample file: exit $rc"
[ -e "$dir/u2.txt" ] && fail "the UART file was created before the bad sample file was refused"
out="$("$vp" run --firmware "$hello" --trace "$dir/missing/t.vcd" 2>&1)"; rc=$?
[ $rc = 2 ] || fail "--trace into a missing folder: exit $rc"
printf '%s\n' "$out" | grep -q "hello from" && fail "the firmware ran before the bad --trace path was refused"
printf '%s\n' "$out" | grep -q -- "--trace $dir/missing/t.vcd: the folder $dir/missing does not exist" || fail "message: $out"
out="$("$vp" run --workload 2d-city --samples 500 --json "$dir/missing/r.json" 2>&1)"; rc=$?
[ $rc = 2 ] || fail "--json into a missing folder: exit $rc"
printf '%s\n' "$out" | grep -q "plan:" && fail "the firmware ran before the bad --json path was refused"
out="$("$vp" run --workload 2d-city --samples 500 --json "$dir" 2>&1)"; rc=$?
[ $rc = 2 ] || fail "--json naming a folder: exit $rc"
"$vp" run --workload 2d-city --samples 500 --quiet --json "$dir/r.json" --trace "$dir/t.vcd" \
  --set platform.uart.output="$dir/u3.txt" || fail "good run"
[ -s "$dir/r.json" ] && [ -s "$dir/t.vcd" ] && grep -q "plan:" "$dir/u3.txt" || fail "outputs missing: $(ls -A "$dir")"
left="$(ls -A "$dir" | grep -v -x -e r.json -e t.vcd -e u3.txt)"
[ -z "$left" ] || fail "files left behind: $left"
# A run killed before it ends leaves no JSON at all, never a truncated one: it waits for gdb.
"$vp" run --firmware "$hello" --gdb 0 --quiet --json "$dir/killed.json" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 50); do ls -A "$dir" | grep -q '^\.killed\.json\..*\.tmp$' && break; sleep 0.1; done
ls -A "$dir" | grep -q '^\.killed\.json\..*\.tmp$' || fail "no temporary JSON while the run waits"
kill -KILL $pid; wait $pid 2>/dev/null
[ -e "$dir/killed.json" ] && fail "a killed run left killed.json"
echo "ok: outputs checked first, written complete, nothing left behind; a killed run leaves no result"
