#!/usr/bin/env bash
# gdb_reattach.sh VP LOOP_BENCH_ELF: gdb sessions one after the other on the same port.
# gdb-multiarch A breaks at main and detaches: the firmware runs on; A connects again (a second
# session), finds the core in the benchmark's kernel, reads minstret and detaches; a second
# gdb-multiarch B connects (a third session), finds minstret further on and detaches. The run
# ends normally with the plain run's checksum, instructions, cycles and simulated time.
set -u
vp="$1"; elf="$2"
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
vpid=""; dir="$(mktemp -d)"; trap 'rm -rf "$dir"; [ -z "$vpid" ] || kill "$vpid" 2>/dev/null' EXIT
fail() { echo "FAIL: $1"; exit 1; }
"$vp" run --firmware "$elf" --json "$dir/plain.json" >"$dir/plain.out" 2>&1 || fail "the plain run failed"
# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
start_vp_gdb 120 --firmware "$elf" --json "$dir/gdb.json"
cat >"$dir/a.gdb" <<GDB
set architecture riscv:rv32
target remote 127.0.0.1:$port
break main
continue
delete
detach
target remote 127.0.0.1:$port
info symbol (char *) \$pc
printf "A MINSTRET %u\n", \$minstret
detach
GDB
cat >"$dir/b.gdb" <<GDB
set architecture riscv:rv32
target remote 127.0.0.1:$port
info symbol (char *) \$pc
printf "B MINSTRET %u\n", \$minstret
detach
GDB
timeout -k 2 30 gdb-multiarch -nx -batch -x "$dir/a.gdb" "$elf" >"$dir/a.out" 2>&1
timeout -k 2 30 gdb-multiarch -nx -batch -x "$dir/b.gdb" "$elf" >"$dir/b.out" 2>&1
wait "$vpid"; vprc=$?; vpid=""
cat "$dir/a.out" "$dir/b.out"; grep "gdb server" "$dir/vp.err"
grep -q "Breakpoint 1, main" "$dir/a.out" || fail "A did not stop at main"
[ "$(grep -c 'Remote target) detached' "$dir/a.out")" -eq 2 ] || fail "A did not detach twice"
grep -q 'Remote target) detached' "$dir/b.out" || fail "B did not detach"
grep -qE "kernel.* in section .text" "$dir/a.out" || fail "A's second session is not in the kernel"
grep -qE "kernel.* in section .text" "$dir/b.out" || fail "B's session is not in the kernel"
a="$(grep -oE 'A MINSTRET [0-9]+' "$dir/a.out" | grep -oE '[0-9]+$')"
b="$(grep -oE 'B MINSTRET [0-9]+' "$dir/b.out" | grep -oE '[0-9]+$')"
[ -n "$a" ] && [ -n "$b" ] && [ "$b" -gt "$a" ] || fail "minstret did not advance between the sessions ($a, $b)"
[ "$(grep -c 'client connected' "$dir/vp.err")" -eq 3 ] || fail "not three sessions"
[ "$(grep -c 'ended (detached); still listening' "$dir/vp.err")" -eq 3 ] || fail "a session did not end detached"
[ "$vprc" -eq 0 ] || fail "VP exit code $vprc"
grep -q "checksum 0x[0-9a-f]* (expected" "$dir/vp.out" || fail "no checksum line"
diff <(grep -oE 'checksum 0x[0-9a-f]+' "$dir/plain.out") <(grep -oE 'checksum 0x[0-9a-f]+' "$dir/vp.out") ||
  fail "the checksum differs from the plain run's"
timing() { "$json" get "$1" instructions cycles simulated_ps firmware_exit_code || echo "unreadable: $1"; }
diff <(timing "$dir/plain.json") <(timing "$dir/gdb.json") || fail "the timing differs from the plain run's"
echo "ok: three sessions on one port, minstret $a then $b"
