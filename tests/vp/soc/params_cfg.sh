#!/usr/bin/env bash
# params_cfg.sh VP ARBORIST_JSON DIR HELLO.elf: `arborist-vp params --format cfg` writes a file that --config reads back
# to the same configuration: the listing after --config FILE equals the one with the presets and
# --set overrides that made FILE, FILE written again from it is the same file, and a run with
# --config FILE records the same parameters and parameter hash as one with the overrides.
set -u
vp="$1"; aj="$2"; dir="$3"; hello="$4"
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
conf=(--preset asic-tigris --set core.dmi=false --set accel.clock_hz=4.5e8 --set platform.ram.read_latency=3
      --set platform.uart.output="$dir/u a.txt")
"$vp" params "${conf[@]}" --format cfg >"$dir/a.cfg" || fail "params --format cfg"
"$vp" params "${conf[@]}" >"$dir/want.txt" || fail "params"
"$vp" params --config "$dir/a.cfg" >"$dir/got.txt" || fail "params --config"
cmp -s "$dir/want.txt" "$dir/got.txt" || { diff "$dir/want.txt" "$dir/got.txt" | head; fail "another configuration"; }
grep -q '^accel.clock_hz = 4.5e8 ' "$dir/a.cfg" || fail "no accel.clock_hz line"
grep -q '(default 1)' "$dir/got.txt" || fail "the overrides do not show as changed"
"$vp" params --config "$dir/a.cfg" --format cfg >"$dir/b.cfg" || fail "params --config --format cfg"
cmp -s "$dir/a.cfg" "$dir/b.cfg" || fail "the file read back writes another file"
for how in set cfg; do
  if [ $how = set ]; then a=("${conf[@]}"); else a=(--config "$dir/a.cfg"); fi
  "$vp" run --firmware "$hello" "${a[@]}" --quiet --json "$dir/$how.json" >/dev/null || fail "run with $how"
done
for f in provenance.platform.params provenance.platform.params_hash; do
  [ "$("$aj" get "$dir/set.json" $f)" = "$("$aj" get "$dir/cfg.json" $f)" ] || fail "$f differs"
done
"$vp" params --format xml >/dev/null 2>&1 && fail "--format xml accepted"
out="$("$vp" params --set platform.uart.output='a#b' --format cfg 2>&1)" && fail "a '#' value written"
printf '%s\n' "$out" | grep -q "platform.uart.output=a#b: a config file cannot hold this value" || fail "message: $out"
echo "ok: $(grep -c ' = ' "$dir/a.cfg") parameters read back the same"
