# `arborist-vp plot` and `arborist-vp explore` (docs/explore.md): images drawn from a small sweep
# and checked, bad input, and a design-space search killed and resumed. Labels plot and explore.
set(VP $<TARGET_FILE:arborist-vp>)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(D ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME plot.images COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_images.sh ${VP} ${D}/plot.toml ${OUT}/images)
set_tests_properties(plot.images PROPERTIES LABELS plot TIMEOUT 90 FIXTURES_SETUP plot_store)

# Bad input: the message names it, exit 2.
function(plot_bad name regex)
  add_test(NAME plot.bad.${name} COMMAND ${EXPECT} 2 "${regex}" sh -c "${ARGN}")
  set_tests_properties(plot.bad.${name} PROPERTIES LABELS plot TIMEOUT 60)
endfunction()
plot_bad(no_store "error: store ${OUT}/none: no such directory" "${VP} plot ${OUT}/none")
plot_bad(not_a_store "error: store ${D}: no results.jsonl in it" "${VP} plot ${D}")
plot_bad(empty_store "error: store ${OUT}/empty: empty \\(no point stored"
         "rm -rf ${OUT}/empty && mkdir -p ${OUT}/empty && : >${OUT}/empty/results.jsonl && ${VP} plot ${OUT}/empty")
plot_bad(unknown_metric "error: --y latency: unknown metric .*metrics: .*latency_ms"
         "${VP} plot ${OUT}/images/store --y latency --out ${OUT}/bad_metric")
plot_bad(unknown_axis "error: --x planner: not an axis of store .* \\(its axes: seed, preset, accel.kd.search.bucket_units\\)"
         "${VP} plot ${OUT}/images/store --x planner --out ${OUT}/bad_axis")
set_tests_properties(plot.bad.unknown_metric plot.bad.unknown_axis PROPERTIES FIXTURES_REQUIRED plot_store)
add_test(NAME plot.listed_in_help COMMAND ${EXPECT} 0 "arborist-vp plot STORE.*arborist-vp explore SPEC --study DIR"
         sh -c "${VP} --help | tr '\\n' ' '")
set_tests_properties(plot.listed_in_help PROPERTIES LABELS "plot;explore" TIMEOUT 60)

# A search of 16 trials killed while a trial runs and resumed; an uninterrupted study to compare.
add_test(NAME explore.resume_kill9 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume_kill9.sh ${VP} ${D}/search.toml
         ${OUT}/resume)
set_tests_properties(explore.resume_kill9 PROPERTIES LABELS explore TIMEOUT 120)
# A bad spec: the message names its key, exit 2.
function(explore_bad name regex)
  add_test(NAME explore.bad.${name} COMMAND ${EXPECT} 2 "${regex}"
           sh -c "rm -rf ${OUT}/bad_${name} && ${VP} explore ${D}/bad/${name}.toml --study ${OUT}/bad_${name}")
  set_tests_properties(explore.bad.${name} PROPERTIES LABELS explore TIMEOUT 60)
endfunction()
explore_bad(unknown_param "error: spec .*: space.accel.tree.unit: unknown parameter 'accel.tree.unit'.*did you mean accel.tree.units")
explore_bad(bad_range "error: spec .*: space.accel.tree.units: low < high, two finite numbers, not 8 and 2")
explore_bad(out_of_range "error: spec .*: space.accel.tree.units\\[1\\]: accel.tree.units = \"300\": '300' is out of range")
explore_bad(unknown_objective "error: spec .*: objectives: area: not a metric of the result \\(metrics: area_mm2, ")
explore_bad(bad_budget "error: spec .*: budget: the number of trials, an integer >= 1, not 0")
add_test(NAME explore.in_use COMMAND ${EXPECT} 3 "error: study .*/in_use is in use by another arborist-vp explore"
         sh -c "rm -rf ${OUT}/in_use && mkdir -p ${OUT}/in_use && flock ${OUT}/in_use/explore.lock \
                ${VP} explore ${D}/search.toml --study ${OUT}/in_use")
add_test(NAME explore.other_spec COMMAND ${EXPECT} 2 "error: study .* was made from another spec \\(sampler_seed differ\\)"
         sh -c "rm -rf ${OUT}/other && ${VP} explore ${D}/search.toml --study ${OUT}/other --trials 1 --no-plot \
                >/dev/null 2>&1 && ${VP} explore ${D}/search.toml --study ${OUT}/other --trials 1 --sampler-seed 8")
set_tests_properties(explore.in_use explore.other_spec PROPERTIES LABELS explore TIMEOUT 60)
# The install tree: arborist-vp finds both tools beside the sweep tool in share/arborist-vp/sweep/.
add_test(NAME explore.install_tree COMMAND ${EXPECT} 0 "usage: arborist-vp plot .*usage: arborist-vp explore .*--study DIR"
         sh -c "rm -rf ${OUT}/inst && ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${OUT}/inst --component vp \
                >/dev/null && (${OUT}/inst/bin/arborist-vp plot --help && ${OUT}/inst/bin/arborist-vp explore --help) \
                | tr '\\n' ' '")
set_tests_properties(explore.install_tree PROPERTIES LABELS "plot;explore" TIMEOUT 60)
add_test(NAME explore.failing_trial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/failing_trial.sh ${VP} ${D}/failing.toml
         ${OUT}/failing)
set_tests_properties(explore.failing_trial PROPERTIES LABELS explore TIMEOUT 60)
