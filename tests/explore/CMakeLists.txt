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
