#!/usr/bin/env bash
# log_levels.sh VP HELLO.elf: --log-level sets how much of sc_report shows, for every message
# type or for one module's. The core reports its start and stop at SC_DEBUG verbosity; the
# control unit a failed query as a warning and an info.
set -u
vp="$1"; hello="$2"
fail() { echo "FAIL: $*"; exit 1; }
has() { printf '%s\n' "$1" | grep -q -- "$2"; }
core_debug="Info: arborist/vp/core: starts at pc 0x"
out="$("$vp" run --firmware "$hello" 2>&1)" || fail "default run"
has "$out" "$core_debug" && fail "debug messages shown by default"
out="$("$vp" run --firmware "$hello" --log-level debug 2>&1)" || fail "--log-level debug"
has "$out" "$core_debug" || fail "--log-level debug: no debug message: $out"
out="$("$vp" run --firmware "$hello" --log-level arborist/vp/core=debug 2>&1)" || fail "per module"
has "$out" "$core_debug" || fail "--log-level arborist/vp/core=debug: no debug message: $out"
out="$("$vp" run --firmware "$hello" --log-level arborist/vp/platform/router=debug 2>&1)" || fail "another module"
has "$out" "$core_debug" && fail "--log-level arborist/vp/platform/router=debug showed the core's debug messages"
bad=(run --workload 2d-city --samples 500 --set accel.map_mem.size=64K)
out="$("$vp" "${bad[@]}" 2>&1)"
has "$out" "Info: arborist/vp/control: query failed" || fail "default: the info is missing: $out"
has "$out" "Warning: arborist/vp/control" || fail "default: the warning is missing: $out"
out="$("$vp" "${bad[@]}" --log-level warning 2>&1)"
has "$out" "Info: arborist/vp/control" && fail "--log-level warning showed an info"
has "$out" "Warning: arborist/vp/control" || fail "--log-level warning hid the warning"
out="$("$vp" "${bad[@]}" --log-level arborist/vp/control=error 2>&1)"
has "$out" "arborist/vp/control:" && fail "arborist/vp/control=error showed its warning or info: $out"
out="$("$vp" "${bad[@]}" --log-level error --log-level arborist/vp/control=info 2>&1)"
has "$out" "Info: arborist/vp/control: query failed" || fail "a module's level does not override the global one"
out="$("$vp" run --firmware "$hello" --log-level loud 2>&1)"; rc=$?
[ $rc = 2 ] && has "$out" "--log-level loud: unknown level 'loud'" || fail "bad level: exit $rc: $out"
echo "ok: --log-level sets the messages shown, globally and per module"
