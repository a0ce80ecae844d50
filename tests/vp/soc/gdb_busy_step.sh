#!/usr/bin/env bash
# gdb_busy_step.sh VP PLAN_ELF SOURCE: stepping while an accelerator query runs. Starts the plan
# firmware with --plan-flags 8 (it computes in a loop until the accelerator's interrupt) under
# --gdb, breaks in that loop, lets it run 15000 iterations (past the DMA and the build, into the
# search, where the accelerator synchronises often) and single-steps it 3000 times: the pc moves
# every time and the loop counter advances by exactly 600 (5 instructions an iteration), also
# across the points where the core synchronises with the accelerator (a long quantum, so that
# those are the accelerator's horizons, not quantum ends).
set -u
vp="$1"; elf="$2"; src="$3"
dir="$(mktemp -d)"; trap 'rm -rf "$dir"; kill "$vpid" 2>/dev/null' EXIT
line="$(grep -n 'g_spins = g_spins + 1' "$src" | head -1 | cut -d: -f1)"
[ -n "$line" ] || { echo "FAIL: the loop line is not in $src"; exit 1; }
# The loop's body (gdb's breakpoint on the line lands on its head, run once): the first
# instruction of the line's second block in the line table.
body="$(riscv64-unknown-elf-objdump -d -l "$elf" | awk -v l="main.cpp:$line (discriminator" 'index($0, l) {f = 1; next} f && /^ *8[0-9a-f]+:/ {sub(":", "", $1); print $1; exit}')"
[ -n "$body" ] || { echo "FAIL: the loop body of line $line is not in the line table"; exit 1; }
# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
start_vp_gdb 90 --firmware "$elf" --workload 2d-maze --seed 7 --samples 4000 --plan-flags 8 --set core.quantum_ns=100000
cat >"$dir/steps.gdb" <<GDB
set architecture riscv:rv32
target remote 127.0.0.1:$port
break *0x$body
continue
continue 15000
delete
set \$g0 = '(anonymous namespace)::g_spins'
set \$i = 0
set \$same = 0
while \$i < 3000
  set \$p = \$pc
  stepi
  if \$pc == \$p
    set \$same = \$same + 1
  end
  set \$i = \$i + 1
end
printf "STEPS %d SAME %d SPINS %d AT 0x%x\n", \$i, \$same, '(anonymous namespace)::g_spins' - \$g0, \$pc
kill
GDB
timeout -k 2 80 gdb-multiarch -nx -batch -x "$dir/steps.gdb" "$elf" >"$dir/gdb.out" 2>&1
wait "$vpid"; vprc=$?
grep -E "Breakpoint 1|STEPS" "$dir/gdb.out"
grep -q "Breakpoint 1," "$dir/gdb.out" || { echo "FAIL: no stop in the loop"; cat "$dir/gdb.out" "$dir/vp.err"; exit 1; }
# The loop is 5 instructions (load, add, store, load, branch): 3000 steps from its first are
# 600 iterations, back at its first instruction. A step that executed nothing shows as fewer.
grep -q "STEPS 3000 SAME 0 SPINS 600 AT 0x$body" "$dir/gdb.out" || { echo "FAIL: a stepi did not execute exactly one instruction"; tail -20 "$dir/gdb.out"; exit 1; }
[ "$vprc" -ne 124 ] || { echo "FAIL: the VP did not end after kill"; exit 1; }
echo "ok: 3000 single steps while the query ran"
