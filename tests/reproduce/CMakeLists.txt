# scripts/reproduce (docs/reproduce.md): --smoke twice, its report checked (label reproduce, in
# the default suite); the default mode (about 20 minutes on 2 cores: label chip-long, left out of
# scripts/test's default run). Bad input and a VP without the features it needs: exit codes.
set(VP $<TARGET_FILE:arborist-vp>)
set(BUILD ${CMAKE_BINARY_DIR})
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(REPRO ${CMAKE_SOURCE_DIR}/scripts/reproduce)
add_test(NAME reproduce.smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh ${CMAKE_SOURCE_DIR} ${BUILD}
                                      ${CMAKE_CURRENT_BINARY_DIR}/smoke --smoke)
set_tests_properties(reproduce.smoke PROPERTIES LABELS reproduce TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME reproduce.default COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh ${CMAKE_SOURCE_DIR} ${BUILD}
                                        ${CMAKE_CURRENT_BINARY_DIR}/default default)
set_tests_properties(reproduce.default PROPERTIES LABELS "reproduce;chip-long" TIMEOUT 7200 RUN_SERIAL TRUE)
add_test(NAME reproduce.bad_section COMMAND ${EXPECT} 2 "--sections tabl: unknown"
                                            ${REPRO} --no-build --build-dir ${BUILD} --sections tabl)
add_test(NAME reproduce.bad_jobs COMMAND ${EXPECT} 2 "--jobs 0: at least 1" ${REPRO} --no-build --build-dir ${BUILD}
                                         --jobs 0)
set_tests_properties(reproduce.bad_section reproduce.bad_jobs PROPERTIES LABELS reproduce TIMEOUT 60)
add_test(NAME reproduce.missing_features COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/missing_features.sh ${CMAKE_SOURCE_DIR}
                                                 ${BUILD})
set_tests_properties(reproduce.missing_features PROPERTIES LABELS reproduce TIMEOUT 60)
