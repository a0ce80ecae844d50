#!/usr/bin/env bash
# gdb_watch.sh VP GDB_TARGET_ELF: hardware watchpoints through gdb-multiarch on the VP.
# gdb_target's loop makes, ten times: a word store to g_counter, a byte store into g_bytes, a
# word store to g_word, a halfword load of g_word's upper half, a word load and store of g_sum.
# main then reads g_counter and g_sum once. Five watchpoints at once, each counting its hits
# and printing the pc:
#   watch g_counter (word)          10 hits (the stores, not main's load)
#   watch byte 2 of g_word          10 (the word stores)
#   rwatch byte 3 of g_word         10 (the halfword loads, not the stores)
#   awatch g_sum                    21 (its loads and its stores)
#   the byte stores, first run:  watch *(unsigned *)&g_bytes (a word over the bytes): 10
#                    second run: watch g_bytes[3] (one byte): 2, the stores to it (i = 3, 7)
# The server's stop replies (the packet trace) come before the access, with pc at the load or
# store and the first watched byte it touches; gdb then steps it, so each hit shows the pc of
# the next instruction. The firmware's result and the run's instructions, cycles and simulated
# time equal a plain run's, with DMI on (the default) and with DMI off and a 1 ns quantum.
set -u
vp="$1"; elf="$2"
json="${ARBORIST_JSON:?the arborist-json tool (ctest sets ARBORIST_JSON)}"
vpid=""; dir="$(mktemp -d)"; trap 'rm -rf "$dir"; [ -z "$vpid" ] || kill "$vpid" 2>/dev/null' EXIT
fail() { echo "FAIL: $1"; exit 1; }
dis="$(riscv64-unknown-elf-objdump -d "$elf")"
# "ADDR NEXT": the Nth (default first) instruction of FUNCTION whose text matches REGEX, and the
# one after it.
insn() {
  awk -v f="<$1>:" -v re="$2" -v nth="${3:-1}" '$0 ~ f {on = 1; next} on && /^$/ {exit}
    on && found {sub(":", "", $1); print $1; exit}
    on && $0 ~ re && ++seen == nth {sub(":", "", $1); printf "%s ", $1; found = 1}' <<<"$dis"
}
sym() { riscv64-unknown-elf-nm "$elf" | awk -v s="$1" '$3 == s {print $1}'; }
hex() { printf '%x' "$(( $* ))"; }
read -r sw_counter after_counter <<<"$(insn gdb_step 'sw[ \t]')"
read -r sb_bytes after_bytes <<<"$(insn gdb_widths 'sb[ \t]')"
read -r sw_word after_word <<<"$(insn gdb_widths 'sw[ \t]' 1)"
read -r lhu_word after_lhu <<<"$(insn gdb_widths 'lhu[ \t]')"
read -r lw_sum after_lw_sum <<<"$(insn gdb_widths 'lw[ \t].*<g_sum>')"
read -r sw_sum after_sw_sum <<<"$(insn gdb_widths 'sw[ \t]' 2)"
read -r lw_main_sum after_main_sum <<<"$(insn main 'lw[ \t].*<g_sum>')"
for v in sw_counter after_counter sb_bytes after_bytes sw_word after_word lhu_word after_lhu lw_sum after_lw_sum \
         sw_sum after_sw_sum lw_main_sum after_main_sum; do
  [ -n "${!v}" ] || fail "no $v in the disassembly of $elf"
done
g_bytes="$(sym g_bytes)"; g_word="$(sym g_word)"; g_sum="$(sym g_sum)"; g_counter="$(sym g_counter)"
[ -n "$g_bytes" ] && [ -n "$g_word" ] && [ -n "$g_sum" ] && [ -n "$g_counter" ] || fail "symbols missing"

"$vp" run --firmware "$elf" --json "$dir/plain.json" >/dev/null 2>&1 || fail "the plain run failed"
timing() { "$json" get "$1" instructions cycles simulated_ps firmware_exit_code || echo "unreadable: $1"; }

cat >"$dir/watch.gdb.in" <<'GDB'
set architecture riscv:rv32
target remote 127.0.0.1:PORT
break main
continue
delete
set $n_counter = 0
set $n_bytes = 0
set $n_word = 0
set $n_rword = 0
set $n_sum = 0
watch g_counter
commands
  silent
  set $n_counter = $n_counter + 1
  printf "HIT counter pc 0x%x\n", $pc
  continue
end
watch BYTEWATCH
commands
  silent
  set $n_bytes = $n_bytes + 1
  printf "HIT bytes pc 0x%x\n", $pc
  continue
end
watch *((unsigned char *)&g_word + 2)
commands
  silent
  set $n_word = $n_word + 1
  printf "HIT word pc 0x%x\n", $pc
  continue
end
rwatch *((unsigned char *)&g_word + 3)
commands
  silent
  set $n_rword = $n_rword + 1
  printf "HIT rword pc 0x%x\n", $pc
  continue
end
awatch g_sum
commands
  silent
  set $n_sum = $n_sum + 1
  printf "HIT sum pc 0x%x\n", $pc
  continue
end
break exit
commands
  silent
  printf "COUNTS %d %d %d %d %d\n", $n_counter, $n_bytes, $n_word, $n_rword, $n_sum
  delete
  continue
end
continue
GDB

# shellcheck source=gdb_start.sh
. "$(dirname "$0")/gdb_start.sh"
session() {  # session NAME BYTEWATCH BYTEHITS VP-ARGS...
  local name="$1" bytewatch="$2" bytehits="$3"; shift 3
  export ARBORIST_GDB_TRACE=1
  start_vp_gdb 120 --firmware "$elf" --json "$dir/$name.json" "$@"
  unset ARBORIST_GDB_TRACE
  sed -e "s/PORT/$port/" -e "s/BYTEWATCH/$bytewatch/" "$dir/watch.gdb.in" >"$dir/watch.gdb"
  timeout -k 2 100 gdb-multiarch -nx -batch -x "$dir/watch.gdb" "$elf" >"$dir/$name.gdb" 2>&1
  wait "$vpid"; local rc=$?
  vpid=""
  grep -E "watchpoint [0-9]+:|COUNTS|exited" "$dir/$name.gdb"
  [ "$rc" -eq 0 ] || { tail -30 "$dir/$name.gdb"; fail "$name: VP exit code $rc"; }
  grep -q "Hardware watchpoint 2: g_counter" "$dir/$name.gdb" || fail "$name: not a hardware watchpoint"
  grep -q "Hardware read watchpoint 5" "$dir/$name.gdb" || fail "$name: no hardware read watchpoint"
  grep -q "Hardware access (read/write) watchpoint 6: g_sum" "$dir/$name.gdb" || fail "$name: no access watchpoint"
  grep -q "COUNTS 10 $bytehits 10 10 21" "$dir/$name.gdb" || fail "$name: hit counts"
  grep -q "exited normally" "$dir/$name.gdb" || fail "$name: the firmware did not exit normally"
  # Each hit, after gdb stepped the access: the pc of the next instruction.
  local bad
  bad="$(grep '^HIT' "$dir/$name.gdb" | awk -v c="$after_counter" -v b="$after_bytes" -v w="$after_word" \
         -v r="$after_lhu" -v s1="$after_lw_sum" -v s2="$after_sw_sum" -v s3="$after_main_sum" '
    { want = ($2 == "counter") ? c : ($2 == "bytes") ? b : ($2 == "word") ? w : ($2 == "rword") ? r : "";
      if ($2 == "sum") { if ($4 != "0x" s1 && $4 != "0x" s2 && $4 != "0x" s3) print }
      else if ($4 != "0x" want) print }')"
  [ -z "$bad" ] || fail "$name: hits at the wrong pc: $bad"
  # The server's stop replies: before the access, pc at it, the first watched byte touched.
  grep -oE 'gdb -> T05(watch|rwatch|awatch):[0-9a-f]+;thread:1;20:[0-9a-f]{8};' "$dir/vp.err" |
    sed -E 's/gdb -> T05([a-z]+):([0-9a-f]+);thread:1;20:(..)(..)(..)(..);/\1 \2 \6\5\4\3/' | sort | uniq -c \
    >"$dir/$name.stops"
  cat "$dir/$name.stops"
  expect_stops() {  # COUNT KIND ADDR PC
    grep -qE "^ *$1 $2 $3 $4\$" "$dir/$name.stops" || fail "$name: expected $1 stop replies '$2 $3' at pc $4"
  }
  expect_stops 10 watch "$g_counter" "$sw_counter"
  expect_stops 10 watch "$(hex 0x$g_word + 2)" "$sw_word"
  expect_stops 10 rwatch "$(hex 0x$g_word + 3)" "$lhu_word"
  expect_stops 10 awatch "$g_sum" "$lw_sum"
  expect_stops 10 awatch "$g_sum" "$sw_sum"
  expect_stops 1 awatch "$g_sum" "$lw_main_sum"
  # The byte stores (i = 1..10 to g_bytes + i % 4), each reported at the byte it writes.
  if [ "$bytehits" -eq 10 ]; then
    expect_stops 2 watch "$g_bytes" "$sb_bytes"
    expect_stops 3 watch "$(hex 0x$g_bytes + 1)" "$sb_bytes"
    expect_stops 3 watch "$(hex 0x$g_bytes + 2)" "$sb_bytes"
    expect_stops 2 watch "$(hex 0x$g_bytes + 3)" "$sb_bytes"
    [ "$(wc -l <"$dir/$name.stops")" -eq 10 ] || fail "$name: unexpected stop replies"
  else
    expect_stops 2 watch "$(hex 0x$g_bytes + 3)" "$sb_bytes"
    [ "$(wc -l <"$dir/$name.stops")" -eq 7 ] || fail "$name: unexpected stop replies"
  fi
  # Debugging changes nothing the run computes or how long it takes.
  diff <(timing "$dir/plain.json") <(timing "$dir/$name.json") || fail "$name: timing differs from the plain run"
}
session dmi_on '*(unsigned int *)\&g_bytes' 10
session dmi_off 'g_bytes[3]' 2 --set core.dmi=false --set core.quantum_ns=1
echo "ok: watchpoints stop at the access; the run's timing is the plain run's"
