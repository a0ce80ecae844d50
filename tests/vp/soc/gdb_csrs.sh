#!/usr/bin/env bash
# gdb_csrs.sh VP TIMER_IRQ_ELF: the machine CSRs through gdb-multiarch. Breaks in timer_irq's
# interrupt handler and reads the CSRs by name (info registers, p $csr): mcause is the machine
# timer interrupt, mtvec the HAL's trap entry, mie/mip have MTIE/MTIP, mstatus has MPIE with
# MIE clear, mepc lies in main; minstret counts the stepped instruction and mcycle advances;
# a write to mscratch reaches the core (read back after a step); the run then exits normally.
set -u
vp="$1"; elf="$2"
dir="$(mktemp -d)"; trap 'rm -rf "$dir"; kill "$vpid" 2>/dev/null' EXIT
# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
start_vp_gdb 60 --firmware "$elf"
cat >"$dir/csrs.gdb" <<GDB
set architecture riscv:rv32
target remote 127.0.0.1:$port
break '(anonymous namespace)::handler'
continue
info registers mcause mtvec mie mip mstatus mepc mtval mscratch mcycle minstret
printf "MCAUSE 0x%x\n", \$mcause
printf "MTVEC_IS_ENTRY %d\n", \$mtvec == (unsigned int) &arborist_trap_entry
printf "MTIE %d MTIP %d\n", (\$mie >> 7) & 1, (\$mip >> 7) & 1
printf "MIE %d MPIE %d MPP %d\n", (\$mstatus >> 3) & 1, (\$mstatus >> 7) & 1, (\$mstatus >> 11) & 3
info symbol (char *) \$mepc
set \$i0 = \$minstret
set \$c0 = \$mcycle
set \$mscratch = 0x5a5a5a5a
stepi
printf "INSTRET_DELTA %u CYCLE_ADVANCED %d\n", \$minstret - \$i0, \$mcycle > \$c0
printf "MSCRATCH 0x%x\n", \$mscratch
delete
continue
GDB
timeout -k 2 40 gdb-multiarch -nx -batch -x "$dir/csrs.gdb" "$elf" >"$dir/gdb.out" 2>&1
wait "$vpid"; vprc=$?
cat "$dir/gdb.out"
fail() { echo "FAIL: $1"; cat "$dir/vp.err"; exit 1; }
for r in mcause mtvec mie mip mstatus mepc mtval mscratch mcycle minstret; do
  grep -qE "^$r +0x[0-9a-f]+" "$dir/gdb.out" || fail "info registers $r shows no value"
done
grep -q "MCAUSE 0x80000007" "$dir/gdb.out" || fail "mcause is not the machine timer interrupt"
grep -q "MTVEC_IS_ENTRY 1" "$dir/gdb.out" || fail "mtvec is not arborist_trap_entry"
grep -q "MTIE 1 MTIP 1" "$dir/gdb.out" || fail "mie.MTIE / mip.MTIP"
grep -q "MIE 0 MPIE 1 MPP 3" "$dir/gdb.out" || fail "mstatus in the handler"
grep -qE "^main(\(\))? \+ [0-9]+ in section .text" "$dir/gdb.out" || fail "mepc is not in main"
grep -q "INSTRET_DELTA 1 CYCLE_ADVANCED 1" "$dir/gdb.out" || fail "minstret / mcycle over one stepi"
grep -q "MSCRATCH 0x5a5a5a5a" "$dir/gdb.out" || fail "the mscratch write did not reach the core"
grep -q "exited normally" "$dir/gdb.out" || fail "the firmware did not exit normally"
[ "$vprc" -eq 0 ] || fail "VP exit code $vprc"
echo "ok: CSRs through gdb"
