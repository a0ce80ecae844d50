#!/usr/bin/env bash
# provenance.sh VP ARBORIST_JSON DIR HELLO.elf: every chip result records where it came from
# (docs/results.md, Provenance), and a chip query run again from its own provenance (the
# presets, each changed parameter as --set, the workload, seed, N, start, goal, radius, edge
# check and the planner's configuration as flags) gives the same path, cost and cycles: the
# same file, byte for byte.
set -u
vp="$1"; aj="$2"; dir="$3"; hello="$4"
rm -rf "$dir"; mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
get() { "$aj" get "$@" || fail "arborist-json get $*"; }

# vp_run: the firmware's hash and the parameters; no problem or planner.
"$vp" run --firmware "$hello" --set core.dmi=false --quiet --json "$dir/run.json" >/dev/null || fail "hello run"
[ "$(get "$dir/run.json" provenance.tool)" = arborist-vp ] || fail "vp_run tool"
[ "$(get "$dir/run.json" provenance.problem provenance.planner)" = "$(printf 'null\nnull')" ] || fail "vp_run parts"
[ "$(get "$dir/run.json" provenance.platform.params)" = '{"core.dmi": "false"}' ] || fail "vp_run params"
get "$dir/run.json" provenance.platform.firmware_hash | grep -qE '^fnv1a64:[0-9a-f]{16}$' || fail "firmware hash"
get "$dir/run.json" provenance.commit | grep -qE '^([0-9a-f]{40}(-dirty)?|unknown)$' || fail "commit"

# chip_query: a run with a preset, overrides and planner flags.
"$vp" run --workload 2d-city --samples 3000 --seed 9 --planner arborist --max-trees 6 --split histogram \
  --preset asic-tigris+pqr+toolbox --set accel.clock_hz=4.5e8 --set core.quantum_ns=200 \
  --quiet --json "$dir/a.json" >/dev/null || fail "the first query"
p="provenance.problem"; q="provenance.planner"
[ "$(get "$dir/a.json" $p.workload $p.seed $p.samples $q.name $q.max_trees $q.split | tr '\n' ' ')" = \
  "2d-city 9 3000 arborist 6 histogram " ] || fail "problem and planner: $(get "$dir/a.json" $p $q)"
[ "$(get "$dir/a.json" provenance.platform.presets)" = '["asic-tigris+pqr+toolbox"]' ] || fail "presets"
params="$(get "$dir/a.json" provenance.platform.params)"
[ "$params" = '{"core.quantum_ns": "200", "accel.clock_hz": "4.5e8"}' ] || fail "params (the listing's order): $params"

# The same query from its provenance alone.
args=(run --quiet --json "$dir/b.json")
args+=(--workload "$(get "$dir/a.json" $p.workload)" --seed "$(get "$dir/a.json" $p.seed)")
args+=(--samples "$(get "$dir/a.json" $p.samples)" --map-seed "$(get "$dir/a.json" $p.map_seed)")
args+=(--start "$(get "$dir/a.json" $p.start | tr -d '[] ')" --goal "$(get "$dir/a.json" $p.goal | tr -d '[] ')")
args+=(--radius "$(get "$dir/a.json" $p.radius)" --edge-check "$(get "$dir/a.json" $p.edge_check)")
args+=(--planner "$(get "$dir/a.json" $q.name)" --max-trees "$(get "$dir/a.json" $q.max_trees)")
args+=(--beta "$(get "$dir/a.json" $q.beta)" --split "$(get "$dir/a.json" $q.split)")
args+=(--histogram-bins "$(get "$dir/a.json" $q.histogram_bins)" --parents "$(get "$dir/a.json" $q.parents)")
args+=(--iterations "$(get "$dir/a.json" $q.iterations)")
[ "$(get "$dir/a.json" $q.termination_check)" = true ] || args+=(--no-termination-check)
[ "$(get "$dir/a.json" $q.heuristic)" = true ] || args+=(--no-heuristic)
args+=(--kd-build "$(get "$dir/a.json" $q.options.kd_build)" --plan-flags "$(get "$dir/a.json" $q.options.plan_flags)")
for preset in $(get "$dir/a.json" provenance.platform.presets | tr -d '[]",'); do args+=(--preset "$preset"); done
# {"name": "value", ...}: these values hold no quote, comma or blank.
for nv in $(printf '%s' "$params" | tr -d '{} "' | tr ',' ' '); do args+=(--set "${nv/:/=}"); done
"$vp" "${args[@]}" >/dev/null || fail "the query again: ${args[*]}"
for f in success path_cost path cycles provenance.platform.params_hash; do
  [ "$(get "$dir/a.json" $f)" = "$(get "$dir/b.json" $f)" ] || fail "$f differs: ${args[*]}"
done
[ "$(get "$dir/a.json" success)" = true ] || fail "no path"
cmp -s "$dir/a.json" "$dir/b.json" || { diff "$dir/a.json" "$dir/b.json" | head -5; fail "the files differ"; }
echo "ok: provenance recorded; reproduced $(get "$dir/a.json" cycles) cycles, cost $(get "$dir/a.json" path_cost)"
