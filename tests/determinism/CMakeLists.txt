# Determinism: the same query gives byte-identical files (the JSON result, the samples) across
# reruns, thread counts, locales and build presets (same_outputs.sh compares them, leaving out
# the host's wall-clock "timing_ms" line).
set(SAME ${CMAKE_CURRENT_SOURCE_DIR}/same_outputs.sh)
set(ARB $<TARGET_FILE:arborist>)
set(VPX $<TARGET_FILE:arborist-vp>)
set(D ${CMAKE_CURRENT_BINARY_DIR})
set(AJ $<TARGET_FILE:arborist-json>)

function(det_test name)
  add_test(NAME det.${name} COMMAND ${SAME} ${D}/${name} ${ARGN})
  set_tests_properties(det.${name} PROPERTIES LABELS "cli" TIMEOUT 300 ENVIRONMENT "ARBORIST_JSON=${AJ}")
endfunction()

set(HQ plan --workload 2d-city --samples 4000 --seed 4 --start 5.5,5.5 --goal 1018.25,1018.5
       --json @OUT@/r.json --samples-out @OUT@/s.txt)
set(VQ run --workload 2d-city --samples 3000 --seed 9 --quiet --json @OUT@/r.json)
foreach(p fmt arborist bfmt iafmt)
  det_test(rerun.arborist.${p} ${ARB} ${HQ} --planner ${p} ::: ${ARB} ${HQ} --planner ${p})
endforeach()
det_test(rerun.vp.fmt ${VPX} ${VQ} ::: ${VPX} ${VQ})
det_test(rerun.vp.arborist ${VPX} ${VQ} --planner arborist ::: ${VPX} ${VQ} --planner arborist)
# The planners that use threads (Arborist's expansions and neighbour prefetch).
foreach(p arborist naive-split)
  det_test(threads.${p} ${ARB} ${HQ} --planner ${p} --threads 1 ::: ${ARB} ${HQ} --planner ${p} --threads 4)
endforeach()
det_test(threads.arborist_arm ${ARB} plan --workload 5d-arm --samples 3000 --seed 2 --planner arborist --threads 1
         --json @OUT@/r.json ::: ${ARB} plan --workload 5d-arm --samples 3000 --seed 2 --planner arborist --threads 3
         --json @OUT@/r.json)
# A German locale (decimal comma) must not reach the files nor the parsing of the inputs.
set(LOC ${D}/locales)
add_test(NAME det.locale_setup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/locale_setup.sh ${LOC})
set_tests_properties(det.locale_setup PROPERTIES LABELS "cli" TIMEOUT 120 FIXTURES_SETUP de_locale)
set(DE env LOCPATH=${LOC} LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8)
det_test(locale.arborist env LC_ALL=C ${ARB} ${HQ} --planner arborist ::: ${DE} ${ARB} ${HQ} --planner arborist)
det_test(locale.vp env LC_ALL=C ${VPX} ${VQ} --planner arborist --set accel.clock_hz=4.5e8
         ::: ${DE} ${VPX} ${VQ} --planner arborist --set accel.clock_hz=4.5e8)
set_tests_properties(det.locale.arborist det.locale.vp PROPERTIES FIXTURES_REQUIRED de_locale)
# Release against debug: registered when the debug build (scripts/determinism makes it) has
# the two front ends.
set(DBG ${CMAKE_SOURCE_DIR}/build/debug)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug" AND EXISTS ${DBG}/host/arborist AND EXISTS ${DBG}/vp/arborist-vp)
  det_test(debug.arborist ${ARB} ${HQ} --planner arborist ::: ${DBG}/host/arborist ${HQ} --planner arborist)
  det_test(debug.arborist_fmt ${ARB} ${HQ} --planner fmt ::: ${DBG}/host/arborist ${HQ} --planner fmt)
  det_test(debug.vp ${VPX} ${VQ} --planner arborist ::: ${DBG}/vp/arborist-vp ${VQ} --planner arborist)
  det_test(debug.vp_fmt ${VPX} ${VQ} ::: ${DBG}/vp/arborist-vp ${VQ})
  # Two builds: the provenance names each one's commit state and firmware ELF (docs/results.md).
  set_tests_properties(det.debug.arborist det.debug.arborist_fmt det.debug.vp det.debug.vp_fmt PROPERTIES
                       ENVIRONMENT "ARBORIST_JSON=${AJ};ARBORIST_SAME_SKIP_PROVENANCE=1")
endif()
