# The RTL blocks: lint, co-verification against their TLM models, and the whole chip with an
# RTL block swapped in.
set_property(DIRECTORY PROPERTY LABELS rtl)

# chip.rtl.NAME.<workload>: the five workloads planned all-TLM and with BLOCKS' RTL swapped in
# (chip_with_rtl.sh; a list, or all), the optional flags going to both runs.
function(arborist_chip_rtl name blocks)
  foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
    add_test(NAME chip.rtl.${name}.${wl}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chip_with_rtl.sh $<TARGET_FILE:arborist-vp>
                     $<TARGET_FILE:arborist-json> ${wl} ${blocks} ${ARGN})
    set_tests_properties(chip.rtl.${name}.${wl} PROPERTIES TIMEOUT 600 LABELS "rtl;chip")
  endforeach()
endfunction()

arborist_test(rtl_commit_arbiter_test SOURCES commit_arbiter_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_test(rtl_balance_fifo_test SOURCES balance_fifo_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_test(rtl_tree_unit_heap_test SOURCES tree_unit_heap_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_test(rtl_query_identifier_test SOURCES query_identifier_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)

# verilator --lint-only -Wall on every RTL file (each module as the top, with the package).
file(GLOB_RECURSE _rtl_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/*.sv)
foreach(sv ${_rtl_files})
  get_filename_component(mod ${sv} NAME_WE)
  if(mod MATCHES "_pkg$")
    continue()
  endif()
  add_test(NAME rtl.lint.${mod}
           COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lib/arborist_fp32_pkg.sv
                   ${PROJECT_SOURCE_DIR}/rtl/lib/arborist_fp64_pkg.sv ${sv} --top-module ${mod})
  set_tests_properties(rtl.lint.${mod} PROPERTIES LABELS rtl)
endforeach()

# The whole chip with the RTL block in place of its TLM model: the same path, cost, cycles
# and counters, on every workload.
arborist_chip_rtl(arbiter arbiter)

# The register package generated from arborist_regs.def: every item with its value (read from
# the built file), lint-clean, and its committed copy (rtl/lib) up to date.
set(_regs_pkg ${PROJECT_BINARY_DIR}/rtl/arborist_regs_pkg.sv)
arborist_test(rtl_regs_pkg_test SOURCES regs_pkg_test.cpp LIBS arborist_regmap LABELS rtl)
target_compile_definitions(rtl_regs_pkg_test PRIVATE ARBORIST_REGS_PKG="${_regs_pkg}")
add_dependencies(rtl_regs_pkg_test arborist_regs_pkg)
add_test(NAME rtl.lint.arborist_regs_pkg COMMAND verilator --lint-only -Wall ${_regs_pkg})
add_test(NAME rtl.regs_pkg.current
         COMMAND sh -c "cmp \"$0\" \"$1\" || { echo 'FAIL: rtl/lib/arborist_regs_pkg.sv is out of date: run \
arborist_regmap_doc --sv-package rtl/lib/arborist_regs_pkg.sv'; exit 1; }"
                 ${_regs_pkg} ${PROJECT_SOURCE_DIR}/rtl/lib/arborist_regs_pkg.sv)
set_tests_properties(rtl.lint.arborist_regs_pkg rtl.regs_pkg.current PROPERTIES LABELS rtl)

# --wave: each RTL block's signals in an FST file with a GTKWave save file beside it.
add_test(NAME rtl.wave.arbiter
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_arbiter arbiter)
set_tests_properties(rtl.wave.arbiter PROPERTIES TIMEOUT 300 LABELS rtl)
add_test(NAME rtl.wave.all
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_all
                 arbiter,pqr.bfifo,split,tree,pqr.qid,min_connect,lpe.rob,kd.hqd.qf,collision,kd.search.bucket_datapath
                 "--split histogram --set accel.kd.hqd.enabled=true")
set_tests_properties(rtl.wave.all PROPERTIES TIMEOUT 300 LABELS rtl)

# The same for the Balance FIFO, on the Toolbox preset (which has it on).
arborist_chip_rtl(bfifo pqr.bfifo)

# The same for the Query Identifier.
arborist_chip_rtl(qid pqr.qid)

# Every block with RTL swapped in at once (--rtl all), on the embedded workloads and, where the
# data folder has them, on the paper's real maps.
set(_real_maps 2d-city=boston_city/Boston_0_1024.map 2d-maze=maze512/maze512-32-9.map
               3d-drone=octomap_geb079/geb079.bt 5d-arm=rtrbench_arm/Map-C.txt 7d-arm=rtrbench_arm/Map-C.txt)
# The real maze's corridors need more samples than the default 3000 for a path (seed 1).
set(_real_n_2d-maze "--samples 10000")
arborist_chip_rtl(all all "--split histogram")
foreach(entry ${_real_maps})
  string(REPLACE "=" ";" entry ${entry})
  list(GET entry 0 wl)
  list(GET entry 1 map)
  if(EXISTS ${ARBORIST_WORKLOAD_DATA}/${map})
    add_test(NAME chip.rtl.all.real.${wl}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chip_with_rtl.sh $<TARGET_FILE:arborist-vp>
                     $<TARGET_FILE:arborist-json> ${wl} all
                     "--split histogram --map ${ARBORIST_WORKLOAD_DATA}/${map} ${_real_n_${wl}}")
    set_tests_properties(chip.rtl.all.real.${wl} PROPERTIES TIMEOUT 900 LABELS "rtl;chip;real-data")
  endif()
endforeach()

# The synthesis report (scripts/synth-report) on the blocks' small configurations.
add_test(NAME rtl.synth_report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/synth_report.sh $<TARGET_FILE:arborist-vp> ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
# Minutes of yosys: label synth, which the default suite leaves out and .ci/run runs on its own.
set_tests_properties(rtl.synth_report PROPERTIES LABELS "rtl;synth" TIMEOUT 1800)

# The Split Detector (histogram mode: --split histogram, which the RTL implements): co-verification,
# the whole chip on every workload, and its waveform.
arborist_test(rtl_split_detector_test SOURCES split_detector_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_chip_rtl(split split "--split histogram")
add_test(NAME rtl.wave.split
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_split split "--split histogram")
set_tests_properties(rtl.wave.split PROPERTIES TIMEOUT 300 LABELS rtl)

# The Tree Units with their heap in RTL (all eight of the Toolbox preset).
arborist_chip_rtl(tree tree)

# A float library against the host (arborist_float_lib_test(fp32): rtl/lib/arborist_fp32_pkg.sv,
# its test bench fp32_lib_tb.sv, lint-checked too, and fp32_lib_test.cpp; the Verilated model in a
# library of its own, the tests' warnings not being for generated code).
function(arborist_float_lib_test fp)
  set(pkg ${PROJECT_SOURCE_DIR}/rtl/lib/arborist_${fp}_pkg.sv)
  set(tb ${CMAKE_CURRENT_SOURCE_DIR}/${fp}_lib_tb.sv)
  add_library(rtl_${fp}_lib_tb STATIC)
  verilate(rtl_${fp}_lib_tb PREFIX V${fp}_lib_tb TOP_MODULE ${fp}_lib_tb SOURCES ${pkg} ${tb}
           VERILATOR_ARGS -Wall -Wno-fatal)
  arborist_test(rtl_${fp}_lib_test SOURCES ${fp}_lib_test.cpp LIBS rtl_${fp}_lib_tb LABELS rtl)
  add_test(NAME rtl.lint.${fp}_lib_tb COMMAND verilator --lint-only -Wall ${pkg} ${tb} --top-module ${fp}_lib_tb)
  set_tests_properties(rtl.lint.${fp}_lib_tb PROPERTIES LABELS rtl)
endfunction()

# The binary32 library against the host's float.
arborist_float_lib_test(fp32)

# The Min-Connect Unit: co-verification against its TLM model; the whole chip with its RTL (the
# lists carry their costs: the Toolbox preset has the neighbour cache on); its waveform alone.
arborist_test(rtl_min_connect_test SOURCES min_connect_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_chip_rtl(min_connect min_connect)
add_test(NAME rtl.wave.min_connect
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_min_connect min_connect)
set_tests_properties(rtl.wave.min_connect PROPERTIES TIMEOUT 300 LABELS rtl)

# The LPE's reorder buffer: co-verification against its TLM model; the whole chip with its RTL on
# the five workloads with the LPE on (the Toolbox preset has it off: there the buffers only start
# queries; map seed 2, on which each workload finds its path at these N), with Arborist and, on the
# LPE's other schedulers, FMT*, BFMT* and the exact mode (the commit stage's head reads are theirs),
# each run required to have issued, committed and flushed through the RTL; its waveform alone.
arborist_test(rtl_reorder_buffer_test SOURCES reorder_buffer_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
foreach(planner arborist fmt bfmt arborist-exact)
  arborist_chip_rtl(rob.${planner} lpe.rob "--set accel.lpe.enabled=true --map-seed 2")
  foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
    set_property(TEST chip.rtl.rob.${planner}.${wl} PROPERTY ENVIRONMENT ARBORIST_CHIP_PLANNER=${planner}
                 "ARBORIST_CHIP_NONZERO=accel.lpe.rob.issued accel.lpe.rob.committed accel.lpe.rob.flushed")
  endforeach()
endforeach()
add_test(NAME rtl.wave.lpe.rob
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_rob lpe.rob "--set accel.lpe.enabled=true")
set_tests_properties(rtl.wave.lpe.rob PROPERTIES TIMEOUT 300 LABELS rtl)

# The Query Filter (the Hierarchical Query Distributor's Query History): co-verification against
# its TLM model; the whole chip with its RTL and the distributor on (the Toolbox preset has it
# off), on the Toolbox preset and on the paper's design point (arborist-accel: the Look-ahead
# Planning Engine's speculative queries too), alone and with every RTL block (chip.rtl.all.* has
# the distributor off: the filter is only cleared there), each run required to have looked up,
# hit and recorded through the RTL; its waveform alone.
set(_hqd "--set accel.kd.hqd.enabled=true")
set(_qf_nonzero "ARBORIST_CHIP_NONZERO=accel.kd.hqd.qf.lookups accel.kd.hqd.qf.hits accel.kd.hqd.qf.records")
arborist_test(rtl_query_filter_test SOURCES query_filter_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_chip_rtl(qf kd.hqd.qf ${_hqd})
arborist_chip_rtl(qf_paper kd.hqd.qf "--preset arborist-accel")
foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
  set_property(TEST chip.rtl.qf.${wl} chip.rtl.qf_paper.${wl} PROPERTY ENVIRONMENT ${_qf_nonzero})
endforeach()
add_test(NAME chip.rtl.all_hqd.2d-maze
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chip_with_rtl.sh $<TARGET_FILE:arborist-vp>
                 $<TARGET_FILE:arborist-json> 2d-maze all "--split histogram ${_hqd}")
set_tests_properties(chip.rtl.all_hqd.2d-maze PROPERTIES TIMEOUT 600 LABELS "rtl;chip" ENVIRONMENT ${_qf_nonzero})
add_test(NAME rtl.wave.kd.hqd.qf
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_qf kd.hqd.qf ${_hqd})
set_tests_properties(rtl.wave.kd.hqd.qf PROPERTIES TIMEOUT 300 LABELS rtl)
# The Bucket Unit's distance datapath: co-verification against its TLM model; the whole chip with
# its RTL in every Bucket Unit; its waveform alone.
arborist_test(rtl_bucket_datapath_test SOURCES bucket_datapath_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_chip_rtl(bucket_datapath kd.search.bucket_datapath)
add_test(NAME rtl.wave.bucket_datapath
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_bucket_datapath kd.search.bucket_datapath)
set_tests_properties(rtl.wave.bucket_datapath PROPERTIES TIMEOUT 300 LABELS rtl)
# The binary64 library against the host's double.
arborist_float_lib_test(fp64)

# The 2D Collision Detection Unit: co-verification against its TLM model; the whole chip with its
# RTL (the 2D workloads on the RTL, the others on the TLM model's rules); its waveform alone.
arborist_test(rtl_collision_test SOURCES collision_cov_test.cpp LIBS arborist_rtl LABELS rtl SC_MAIN)
arborist_chip_rtl(collision collision)
add_test(NAME rtl.wave.collision
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wave.sh $<TARGET_FILE:arborist-vp>
                 ${CMAKE_CURRENT_BINARY_DIR}/wave_collision collision)
set_tests_properties(rtl.wave.collision PROPERTIES TIMEOUT 300 LABELS rtl)
