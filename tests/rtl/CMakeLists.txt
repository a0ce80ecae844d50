# The RTL blocks: lint, co-verification against their TLM models, and the whole chip with an
# RTL block swapped in.
set_property(DIRECTORY PROPERTY LABELS rtl)

arborist_test(rtl_commit_arbiter_test SOURCES commit_arbiter_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_test(rtl_balance_fifo_test SOURCES balance_fifo_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)

# verilator --lint-only -Wall on every RTL file (each module as the top, with the package).
file(GLOB_RECURSE _rtl_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/*.sv)
foreach(sv ${_rtl_files})
  get_filename_component(mod ${sv} NAME_WE)
  if(mod MATCHES "_pkg$")
    continue()
  endif()
  add_test(NAME rtl.lint.${mod}
           COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lib/arborist_fp32_pkg.sv ${sv}
                   --top-module ${mod})
  set_tests_properties(rtl.lint.${mod} PROPERTIES LABELS rtl)
endforeach()

# The whole chip with the RTL block in place of its TLM model: the same path, cost, cycles
# and counters, on every workload.
foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
  add_test(NAME chip.rtl.arbiter.${wl}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chip_with_rtl.sh $<TARGET_FILE:arborist-vp> $<TARGET_FILE:arborist-json> ${wl} arbiter)
  set_tests_properties(chip.rtl.arbiter.${wl} PROPERTIES TIMEOUT 600 LABELS "rtl;chip")
endforeach()

# The same for the Balance FIFO, on the Toolbox preset (which has it on).
foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
  add_test(NAME chip.rtl.bfifo.${wl}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chip_with_rtl.sh $<TARGET_FILE:arborist-vp>
                   $<TARGET_FILE:arborist-json> ${wl} pqr.bfifo)
  set_tests_properties(chip.rtl.bfifo.${wl} PROPERTIES TIMEOUT 600 LABELS "rtl;chip")
endforeach()
