# The RTL of the accelerator's blocks, Verilated into C++ models, and the transactors that put
# each behind its block's interface (rtl/README.md).
find_package(verilator REQUIRED HINTS /usr/share/verilator)

# The Commit Arbiter: its table capacity and compare stage are fixed when it is Verilated.
set(ARBORIST_RTL_ARBITER_DEPTH 512)
set(ARBORIST_RTL_ARBITER_COMPARE_CYCLES 1)
set(ARBORIST_RTL_ARBITER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv
                                 ${CMAKE_CURRENT_SOURCE_DIR}/toolbox/commit_arbiter.sv)

add_library(arborist_rtl STATIC transactors/src/commit_arbiter_rtl.cpp)
target_include_directories(arborist_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/transactors/include)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_multitree SystemC::systemc)
target_compile_definitions(arborist_rtl PRIVATE ARBORIST_RTL_ARBITER_DEPTH=${ARBORIST_RTL_ARBITER_DEPTH}
                                                ARBORIST_RTL_ARBITER_COMPARE_CYCLES=${ARBORIST_RTL_ARBITER_COMPARE_CYCLES})
set(_common_args -Wall -Wno-fatal --x-assign 0 --x-initial 0)

# The synthesis report's manifest (scripts/synth-report): per block, its top module, sources,
# the chip's Verilog parameters (those it is Verilated with), a small configuration for the
# quick check and the flip-flops that configuration holds at least (its architectural state),
# and the energy model's block whose area it sits beside; SYNTH_FLAGS, options of yosys's
# `synth` the block needs. One JSON line per block in rtl/synth_blocks.jsonl of the build tree.
set(ARBORIST_RTL_SYNTH_MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/synth_blocks.jsonl)
file(WRITE ${ARBORIST_RTL_SYNTH_MANIFEST} "")
function(arborist_rtl_synth)
  cmake_parse_arguments(A "" "BLOCK;TOP;AREA_BLOCK;SMALL_MIN_FLOPS;SYNTH_FLAGS" "SOURCES;PARAMS;SMALL_PARAMS" ${ARGN})
  set(q "\"")
  list(TRANSFORM A_SOURCES PREPEND ${q})
  list(TRANSFORM A_SOURCES APPEND ${q})
  list(TRANSFORM A_PARAMS REPLACE "^-G" "")
  list(TRANSFORM A_PARAMS PREPEND ${q})
  list(TRANSFORM A_PARAMS APPEND ${q})
  list(TRANSFORM A_SMALL_PARAMS PREPEND ${q})
  list(TRANSFORM A_SMALL_PARAMS APPEND ${q})
  list(JOIN A_SOURCES ", " sources)
  list(JOIN A_PARAMS ", " params)
  list(JOIN A_SMALL_PARAMS ", " small)
  file(APPEND ${ARBORIST_RTL_SYNTH_MANIFEST}
       "{\"block\": \"${A_BLOCK}\", \"top\": \"${A_TOP}\", \"area_block\": \"${A_AREA_BLOCK}\", "
       "\"sources\": [${sources}], \"params\": [${params}], \"small_params\": [${small}], "
       "\"small_min_flops\": ${A_SMALL_MIN_FLOPS}, \"synth_flags\": \"${A_SYNTH_FLAGS}\"}\n")
endfunction()
# Under the sanitizers and the fuzzer the Verilated models (megabytes of generated C++, which those
# builds do not set out to check) are compiled without instrumentation or optimisation, to keep
# those builds short.
if(ARBORIST_SANITIZE OR ARBORIST_FUZZ)
  target_compile_options(arborist_rtl PRIVATE -O0 -g0 -fno-sanitize=all)
endif()
verilate(arborist_rtl PREFIX Vcommit_arbiter TOP_MODULE commit_arbiter TRACE_FST
         SOURCES ${ARBORIST_RTL_ARBITER_SOURCES}
         VERILATOR_ARGS ${_common_args} -GDEPTH=${ARBORIST_RTL_ARBITER_DEPTH}
                        -GCOMPARE_CYCLES=${ARBORIST_RTL_ARBITER_COMPARE_CYCLES})
arborist_rtl_synth(BLOCK arbiter TOP commit_arbiter AREA_BLOCK arbiter SOURCES ${ARBORIST_RTL_ARBITER_SOURCES}
                   PARAMS -GDEPTH=${ARBORIST_RTL_ARBITER_DEPTH} -GCOMPARE_CYCLES=${ARBORIST_RTL_ARBITER_COMPARE_CYCLES}
                   SMALL_PARAMS DEPTH=8 SMALL_MIN_FLOPS 1536)  # 8 entries of 6 x 32 bits
# The test-only broken build: the tree tie-break reversed (the co-verification must catch it).
verilate(arborist_rtl PREFIX Vcommit_arbiter_tieflip TOP_MODULE commit_arbiter TRACE_FST
         SOURCES ${ARBORIST_RTL_ARBITER_SOURCES}
         VERILATOR_ARGS ${_common_args} -GDEPTH=${ARBORIST_RTL_ARBITER_DEPTH}
                        -GCOMPARE_CYCLES=${ARBORIST_RTL_ARBITER_COMPARE_CYCLES} -GTIE_FLIP=1)

# The register map as a SystemVerilog package, generated at build time from
# vp/regmap/arborist_regs.def; rtl/lib/arborist_regs_pkg.sv is its committed copy, as
# vp/regmap/README.md is the tables' (rtl.regs_pkg.current checks that it is up to date).
# (The fuzz build has no register-map tools: it builds the RTL models only.)
if(TARGET arborist_regmap_doc)
  set(ARBORIST_REGS_PKG ${CMAKE_CURRENT_BINARY_DIR}/arborist_regs_pkg.sv)
  add_custom_command(OUTPUT ${ARBORIST_REGS_PKG}
                     COMMAND arborist_regmap_doc --sv-package ${ARBORIST_REGS_PKG}
                     DEPENDS arborist_regmap_doc ${PROJECT_SOURCE_DIR}/vp/regmap/arborist_regs.def
                     COMMENT "Generating arborist_regs_pkg.sv from arborist_regs.def")
  add_custom_target(arborist_regs_pkg ALL DEPENDS ${ARBORIST_REGS_PKG})
endif()

# The RTL blocks' waveforms (arborist-vp run --wave): reading an FST file, the GTKWave save file.
target_sources(arborist_rtl PRIVATE transactors/src/wave.cpp)

# The Balance FIFO: its lanes (Point Memory banks), depth, input width and round size are
# fixed when it is Verilated, to the chip's defaults (accel.point_mem.banks,
# accel.pqr.bfifo.{threshold,in_per_cycle,min_round_lanes}).
set(ARBORIST_RTL_BFIFO_LANES 32)
set(ARBORIST_RTL_BFIFO_THRESHOLD 8)
set(ARBORIST_RTL_BFIFO_IN_PER_CYCLE 8)
set(ARBORIST_RTL_BFIFO_MIN_ROUND_LANES 0)
set(_bfifo_params -GLANES=${ARBORIST_RTL_BFIFO_LANES} -GTHRESHOLD=${ARBORIST_RTL_BFIFO_THRESHOLD}
                  -GIN_PER_CYCLE=${ARBORIST_RTL_BFIFO_IN_PER_CYCLE}
                  -GMIN_ROUND_LANES=${ARBORIST_RTL_BFIFO_MIN_ROUND_LANES})
target_sources(arborist_rtl PRIVATE transactors/src/balance_fifo_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_pqr)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_BFIFO_LANES=${ARBORIST_RTL_BFIFO_LANES} ARBORIST_RTL_BFIFO_THRESHOLD=${ARBORIST_RTL_BFIFO_THRESHOLD}
  ARBORIST_RTL_BFIFO_IN_PER_CYCLE=${ARBORIST_RTL_BFIFO_IN_PER_CYCLE}
  ARBORIST_RTL_BFIFO_MIN_ROUND_LANES=${ARBORIST_RTL_BFIFO_MIN_ROUND_LANES})
verilate(arborist_rtl PREFIX Vbalance_fifo TOP_MODULE balance_fifo TRACE_FST
         SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pqr/balance_fifo.sv VERILATOR_ARGS ${_common_args} ${_bfifo_params})
arborist_rtl_synth(BLOCK pqr.bfifo TOP balance_fifo AREA_BLOCK fifos.arborist
                   SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pqr/balance_fifo.sv PARAMS ${_bfifo_params}
                   SMALL_PARAMS LANES=8 THRESHOLD=4 IN_PER_CYCLE=2 SMALL_MIN_FLOPS 2048)  # 8 x 4 entries of 64 bits
# The test-only broken build: rounds packed in descending lane order (the co-verification must
# catch it).
verilate(arborist_rtl PREFIX Vbalance_fifo_reversed TOP_MODULE balance_fifo TRACE_FST
         SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pqr/balance_fifo.sv
         VERILATOR_ARGS ${_common_args} ${_bfifo_params} -GREVERSE=1)

# The Split Detector (histogram mode): its bins, axis pipelines, points binned and occupancy
# bits scanned per cycle are fixed when it is Verilated, to the chip's defaults
# (accel.split.{max_bins,axis_pipelines,points_per_cycle,lzr_bits_per_cycle}); it keeps a
# tracked histogram for each of up to UNITS Tree Units (accel.tree.units).
set(ARBORIST_RTL_SPLIT_MAX_BINS 1024)
set(ARBORIST_RTL_SPLIT_AXIS_PIPELINES 4)
set(ARBORIST_RTL_SPLIT_POINTS_PER_CYCLE 1)
set(ARBORIST_RTL_SPLIT_LZR_BITS 64)
set(ARBORIST_RTL_SPLIT_UNITS 8)
set(_split_params -GMAX_BINS=${ARBORIST_RTL_SPLIT_MAX_BINS} -GAXIS_PIPELINES=${ARBORIST_RTL_SPLIT_AXIS_PIPELINES}
                  -GPOINTS_PER_CYCLE=${ARBORIST_RTL_SPLIT_POINTS_PER_CYCLE} -GLZR_BITS=${ARBORIST_RTL_SPLIT_LZR_BITS}
                  -GUNITS=${ARBORIST_RTL_SPLIT_UNITS})
set(_split_sources ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv
                   ${CMAKE_CURRENT_SOURCE_DIR}/toolbox/split_detector.sv)
target_sources(arborist_rtl PRIVATE transactors/src/split_detector_rtl.cpp)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_SPLIT_MAX_BINS=${ARBORIST_RTL_SPLIT_MAX_BINS}
  ARBORIST_RTL_SPLIT_AXIS_PIPELINES=${ARBORIST_RTL_SPLIT_AXIS_PIPELINES}
  ARBORIST_RTL_SPLIT_POINTS_PER_CYCLE=${ARBORIST_RTL_SPLIT_POINTS_PER_CYCLE}
  ARBORIST_RTL_SPLIT_LZR_BITS=${ARBORIST_RTL_SPLIT_LZR_BITS} ARBORIST_RTL_SPLIT_UNITS=${ARBORIST_RTL_SPLIT_UNITS})
verilate(arborist_rtl PREFIX Vsplit_detector TOP_MODULE split_detector TRACE_FST
         SOURCES ${_split_sources} VERILATOR_ARGS ${_common_args} ${_split_params})
arborist_rtl_synth(BLOCK split TOP split_detector AREA_BLOCK split SOURCES ${_split_sources} PARAMS ${_split_params}
                   SMALL_PARAMS MAX_BINS=8 MAX_DIMS=2 AXIS_PIPELINES=1 UNITS=1
                   SMALL_MIN_FLOPS 560)  # the counts 1 x 2 x 8 x 32 bits, their non-zero bits, the tracked count
# The test-only broken build: every zero run one bin long (the co-verification must catch it).
verilate(arborist_rtl PREFIX Vsplit_detector_offbyone TOP_MODULE split_detector TRACE_FST
         SOURCES ${_split_sources} VERILATOR_ARGS ${_common_args} ${_split_params} -GLZR_OFF_BY_ONE=1)
# The Tree Unit heap: its heap SRAM capacity (accel.heap_mem.size / 8 entries) and its top
# compare stage (accel.tree.compare_cycles) are fixed when it is Verilated, to the chip's
# defaults; the spill region and the scan burst are its run-time inputs.
set(ARBORIST_RTL_HEAP_DEPTH 256)
set(ARBORIST_RTL_HEAP_COMPARE_CYCLES 1)
set(_heap_sources ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv
                  ${CMAKE_CURRENT_SOURCE_DIR}/toolbox/tree_unit_heap.sv)
set(_heap_params -GDEPTH=${ARBORIST_RTL_HEAP_DEPTH} -GCOMPARE_CYCLES=${ARBORIST_RTL_HEAP_COMPARE_CYCLES})
target_sources(arborist_rtl PRIVATE transactors/src/tree_unit_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_tree)
target_compile_definitions(arborist_rtl PRIVATE ARBORIST_RTL_HEAP_DEPTH=${ARBORIST_RTL_HEAP_DEPTH}
                                                ARBORIST_RTL_HEAP_COMPARE_CYCLES=${ARBORIST_RTL_HEAP_COMPARE_CYCLES})
verilate(arborist_rtl PREFIX Vtree_unit_heap TOP_MODULE tree_unit_heap TRACE_FST
         SOURCES ${_heap_sources} VERILATOR_ARGS ${_common_args} ${_heap_params})
arborist_rtl_synth(BLOCK tree TOP tree_unit_heap AREA_BLOCK tree_unit SOURCES ${_heap_sources} PARAMS ${_heap_params}
                   SMALL_PARAMS DEPTH=16 SMALL_MIN_FLOPS 644)  # every register bit at 16 entries
# The test-only broken build: the id tie-break reversed (the co-verification must catch it).
verilate(arborist_rtl PREFIX Vtree_unit_heap_tieflip TOP_MODULE tree_unit_heap TRACE_FST
         SOURCES ${_heap_sources} VERILATOR_ARGS ${_common_args} ${_heap_params} -GTIE_FLIP=1)
# The Query Identifier: its lanes (entries a group) and compare stages are fixed when it is
# Verilated, to the chip's defaults (accel.pqr.qid.{width,check_cycles}); a record is up to the
# chip's 7 dimensions.
set(ARBORIST_RTL_QID_WIDTH 32)
set(ARBORIST_RTL_QID_MAX_DIMS 7)
set(ARBORIST_RTL_QID_CHECK_CYCLES 1)
set(ARBORIST_RTL_QID_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv
                             ${CMAKE_CURRENT_SOURCE_DIR}/pqr/query_identifier.sv)
set(_qid_params -GWIDTH=${ARBORIST_RTL_QID_WIDTH} -GMAX_DIMS=${ARBORIST_RTL_QID_MAX_DIMS}
                -GCHECK_CYCLES=${ARBORIST_RTL_QID_CHECK_CYCLES})
target_sources(arborist_rtl PRIVATE transactors/src/query_identifier_rtl.cpp)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_QID_WIDTH=${ARBORIST_RTL_QID_WIDTH} ARBORIST_RTL_QID_MAX_DIMS=${ARBORIST_RTL_QID_MAX_DIMS}
  ARBORIST_RTL_QID_CHECK_CYCLES=${ARBORIST_RTL_QID_CHECK_CYCLES})
verilate(arborist_rtl PREFIX Vquery_identifier TOP_MODULE query_identifier TRACE_FST
         SOURCES ${ARBORIST_RTL_QID_SOURCES} VERILATOR_ARGS ${_common_args} ${_qid_params})
arborist_rtl_synth(BLOCK pqr.qid TOP query_identifier AREA_BLOCK qid.pqr SOURCES ${ARBORIST_RTL_QID_SOURCES}
                   PARAMS ${_qid_params}
                   SMALL_PARAMS WIDTH=2 CHECK_CYCLES=2 SMALL_MIN_FLOPS 966)  # 131 group + 835 compare stage bits
# The test-only broken build: the multi-tree rule takes z's own tree (the co-verification must
# catch it).
verilate(arborist_rtl PREFIX Vquery_identifier_treeflip TOP_MODULE query_identifier TRACE_FST
         SOURCES ${ARBORIST_RTL_QID_SOURCES} VERILATOR_ARGS ${_common_args} ${_qid_params} -GTREE_FLIP=1)
# The Min-Connect Unit: its issue interval and compare stage are fixed when it is Verilated, to
# the chip's defaults (accel.min_connect.{ii,compare_cycles}); it takes as many state words a
# cycle as the state table can return (accel.state_mem.banks x .ports, one a port).
set(ARBORIST_RTL_MINC_II 1)
set(ARBORIST_RTL_MINC_COMPARE_CYCLES 1)
set(ARBORIST_RTL_MINC_LANES 32)
# The test-only Slow build: the timing calibration's second point.
set(ARBORIST_RTL_MINC_SLOW_II 2)
set(ARBORIST_RTL_MINC_SLOW_COMPARE_CYCLES 3)
set(_minc_sources ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv
                  ${CMAKE_CURRENT_SOURCE_DIR}/toolbox/min_connect.sv)
target_sources(arborist_rtl PRIVATE transactors/src/min_connect_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_tree)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_MINC_II=${ARBORIST_RTL_MINC_II} ARBORIST_RTL_MINC_COMPARE_CYCLES=${ARBORIST_RTL_MINC_COMPARE_CYCLES}
  ARBORIST_RTL_MINC_LANES=${ARBORIST_RTL_MINC_LANES} ARBORIST_RTL_MINC_SLOW_II=${ARBORIST_RTL_MINC_SLOW_II}
  ARBORIST_RTL_MINC_SLOW_COMPARE_CYCLES=${ARBORIST_RTL_MINC_SLOW_COMPARE_CYCLES})
verilate(arborist_rtl PREFIX Vmin_connect TOP_MODULE min_connect TRACE_FST SOURCES ${_minc_sources}
         VERILATOR_ARGS ${_common_args} -GII=${ARBORIST_RTL_MINC_II}
                        -GCOMPARE_CYCLES=${ARBORIST_RTL_MINC_COMPARE_CYCLES} -GLANES=${ARBORIST_RTL_MINC_LANES})
arborist_rtl_synth(BLOCK min_connect TOP min_connect AREA_BLOCK min_connect SOURCES ${_minc_sources}
                   PARAMS -GII=${ARBORIST_RTL_MINC_II} -GCOMPARE_CYCLES=${ARBORIST_RTL_MINC_COMPARE_CYCLES}
                          -GLANES=${ARBORIST_RTL_MINC_LANES}
                   SMALL_PARAMS LANES=2 SMALL_MIN_FLOPS 384)  # 12 registers of 32 bits, the base's 64
# The test-only broken build: equal sums to the higher id (the co-verification must catch it).
verilate(arborist_rtl PREFIX Vmin_connect_tieflip TOP_MODULE min_connect TRACE_FST SOURCES ${_minc_sources}
         VERILATOR_ARGS ${_common_args} -GII=${ARBORIST_RTL_MINC_II}
                        -GCOMPARE_CYCLES=${ARBORIST_RTL_MINC_COMPARE_CYCLES} -GLANES=${ARBORIST_RTL_MINC_LANES}
                        -GTIE_FLIP=1)
verilate(arborist_rtl PREFIX Vmin_connect_slow TOP_MODULE min_connect TRACE_FST SOURCES ${_minc_sources}
         VERILATOR_ARGS ${_common_args} -GII=${ARBORIST_RTL_MINC_SLOW_II}
                        -GCOMPARE_CYCLES=${ARBORIST_RTL_MINC_SLOW_COMPARE_CYCLES} -GLANES=${ARBORIST_RTL_MINC_LANES})
# The Query Filter (the Hierarchical Query Distributor's Query History): its entries and lookup
# stages are fixed when it is Verilated, to the chip's defaults (accel.kd.hqd.{history_entries,
# filter_cycles}); the entries a set holds are its run-time input.
set(ARBORIST_RTL_QF_ENTRIES 64)
set(ARBORIST_RTL_QF_CYCLES 1)
set(_qf_sources ${CMAKE_CURRENT_SOURCE_DIR}/kdtree/query_filter.sv)
set(_qf_params -GENTRIES=${ARBORIST_RTL_QF_ENTRIES} -GCYCLES=${ARBORIST_RTL_QF_CYCLES})
target_sources(arborist_rtl PRIVATE transactors/src/query_filter_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_kdtree)
target_compile_definitions(arborist_rtl PRIVATE ARBORIST_RTL_QF_ENTRIES=${ARBORIST_RTL_QF_ENTRIES}
                                                ARBORIST_RTL_QF_CYCLES=${ARBORIST_RTL_QF_CYCLES})
verilate(arborist_rtl PREFIX Vquery_filter TOP_MODULE query_filter TRACE_FST SOURCES ${_qf_sources}
         VERILATOR_ARGS ${_common_args} ${_qf_params})
arborist_rtl_synth(BLOCK kd.hqd.qf TOP query_filter AREA_BLOCK fifos.arborist SOURCES ${_qf_sources}
                   PARAMS ${_qf_params} SMALL_PARAMS ENTRIES=8 CYCLES=2
                   SMALL_MIN_FLOPS 296)  # 8 ids of 32 bits, their valid bits, 8 set pointers of 4 bits
# The test-only broken build: a full set's record replaces its newest entry (the co-verification
# must catch it).
verilate(arborist_rtl PREFIX Vquery_filter_evictflip TOP_MODULE query_filter TRACE_FST SOURCES ${_qf_sources}
         VERILATOR_ARGS ${_common_args} ${_qf_params} -GEVICT_FLIP=1)
# The LPE's reorder buffer (one per Tree Unit): its entries and its validate and per-entry flush
# cycles are fixed when it is Verilated, to the chip's defaults
# (accel.lpe.{rob_bytes / entry_bytes, validate_cycles, flush_cycles}).
set(ARBORIST_RTL_ROB_DEPTH 16)
set(ARBORIST_RTL_ROB_VALIDATE_CYCLES 1)
set(ARBORIST_RTL_ROB_FLUSH_CYCLES 1)
# The test-only Small build: a ring of five (not a power of two) and slower stages, the
# calibration's second point.
set(ARBORIST_RTL_ROB_SMALL_DEPTH 5)
set(ARBORIST_RTL_ROB_SMALL_VALIDATE_CYCLES 2)
set(ARBORIST_RTL_ROB_SMALL_FLUSH_CYCLES 3)
set(_rob_sources ${CMAKE_CURRENT_SOURCE_DIR}/lpe/reorder_buffer.sv)
set(_rob_params -GDEPTH=${ARBORIST_RTL_ROB_DEPTH} -GVALIDATE_CYCLES=${ARBORIST_RTL_ROB_VALIDATE_CYCLES}
                -GFLUSH_CYCLES=${ARBORIST_RTL_ROB_FLUSH_CYCLES})
target_sources(arborist_rtl PRIVATE transactors/src/reorder_buffer_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_lpe)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_ROB_DEPTH=${ARBORIST_RTL_ROB_DEPTH} ARBORIST_RTL_ROB_VALIDATE_CYCLES=${ARBORIST_RTL_ROB_VALIDATE_CYCLES}
  ARBORIST_RTL_ROB_FLUSH_CYCLES=${ARBORIST_RTL_ROB_FLUSH_CYCLES} ARBORIST_RTL_ROB_SMALL_DEPTH=${ARBORIST_RTL_ROB_SMALL_DEPTH}
  ARBORIST_RTL_ROB_SMALL_VALIDATE_CYCLES=${ARBORIST_RTL_ROB_SMALL_VALIDATE_CYCLES}
  ARBORIST_RTL_ROB_SMALL_FLUSH_CYCLES=${ARBORIST_RTL_ROB_SMALL_FLUSH_CYCLES})
verilate(arborist_rtl PREFIX Vreorder_buffer TOP_MODULE reorder_buffer TRACE_FST
         SOURCES ${_rob_sources} VERILATOR_ARGS ${_common_args} ${_rob_params})
arborist_rtl_synth(BLOCK lpe.rob TOP reorder_buffer AREA_BLOCK fifos.arborist SOURCES ${_rob_sources}
                   PARAMS ${_rob_params}
                   SMALL_PARAMS DEPTH=4 SMALL_MIN_FLOPS 332)  # 4 x 65 entry bits, the 64-bit head, count, L, index
# The test-only broken build: issue allows L + 1 entries beyond the head (the co-verification must
# catch it).
verilate(arborist_rtl PREFIX Vreorder_buffer_offbyone TOP_MODULE reorder_buffer TRACE_FST
         SOURCES ${_rob_sources} VERILATOR_ARGS ${_common_args} ${_rob_params} -GOFF_BY_ONE=1)
verilate(arborist_rtl PREFIX Vreorder_buffer_small TOP_MODULE reorder_buffer TRACE_FST
         SOURCES ${_rob_sources} VERILATOR_ARGS ${_common_args} -GDEPTH=${ARBORIST_RTL_ROB_SMALL_DEPTH}
                        -GVALIDATE_CYCLES=${ARBORIST_RTL_ROB_SMALL_VALIDATE_CYCLES}
                        -GFLUSH_CYCLES=${ARBORIST_RTL_ROB_SMALL_FLUSH_CYCLES})
# The Bucket Unit's distance datapath: its lanes, cycles a beat and pipeline stages are fixed
# when it is Verilated, to the chip's defaults (accel.kd.search.{dims_per_cycle,
# bucket_unit_point_ii,bucket_unit_pipeline_cycles}); a record is up to the chip's 7 dimensions.
set(ARBORIST_RTL_BU_DIMS_PER_CYCLE 4)
set(ARBORIST_RTL_BU_POINT_II 1)
set(ARBORIST_RTL_BU_PIPELINE 4)
set(ARBORIST_RTL_BU_MAX_DIMS 7)
# The test-only Slow build: the timing calibration's second point.
set(ARBORIST_RTL_BU_SLOW_DIMS_PER_CYCLE 2)
set(ARBORIST_RTL_BU_SLOW_POINT_II 3)
set(ARBORIST_RTL_BU_SLOW_PIPELINE 6)
set(_bu_sources ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp32_pkg.sv ${CMAKE_CURRENT_SOURCE_DIR}/kdtree/bucket_datapath.sv)
set(_bu_params -GDIMS_PER_CYCLE=${ARBORIST_RTL_BU_DIMS_PER_CYCLE} -GPOINT_II=${ARBORIST_RTL_BU_POINT_II}
               -GPIPELINE=${ARBORIST_RTL_BU_PIPELINE} -GMAX_DIMS=${ARBORIST_RTL_BU_MAX_DIMS})
target_sources(arborist_rtl PRIVATE transactors/src/bucket_datapath_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_kdtree)
target_compile_definitions(arborist_rtl PRIVATE
  ARBORIST_RTL_BU_DIMS_PER_CYCLE=${ARBORIST_RTL_BU_DIMS_PER_CYCLE} ARBORIST_RTL_BU_POINT_II=${ARBORIST_RTL_BU_POINT_II}
  ARBORIST_RTL_BU_PIPELINE=${ARBORIST_RTL_BU_PIPELINE} ARBORIST_RTL_BU_MAX_DIMS=${ARBORIST_RTL_BU_MAX_DIMS}
  ARBORIST_RTL_BU_SLOW_DIMS_PER_CYCLE=${ARBORIST_RTL_BU_SLOW_DIMS_PER_CYCLE}
  ARBORIST_RTL_BU_SLOW_POINT_II=${ARBORIST_RTL_BU_SLOW_POINT_II}
  ARBORIST_RTL_BU_SLOW_PIPELINE=${ARBORIST_RTL_BU_SLOW_PIPELINE})
verilate(arborist_rtl PREFIX Vbucket_datapath TOP_MODULE bucket_datapath TRACE_FST SOURCES ${_bu_sources}
         VERILATOR_ARGS ${_common_args} ${_bu_params})
# Without yosys's SAT-based resource sharing: its proofs over the lanes' chained float operations
# exhaust 8 GiB even at one lane (sharing would only merge exclusive operators, which the lanes,
# all used every beat, hardly have).
arborist_rtl_synth(BLOCK kd.search.bucket_datapath TOP bucket_datapath AREA_BLOCK bu SOURCES ${_bu_sources}
                   PARAMS ${_bu_params} SYNTH_FLAGS -noshare
                   SMALL_PARAMS DIMS_PER_CYCLE=1 MAX_DIMS=2 PIPELINE=2
                   SMALL_MIN_FLOPS 590)  # configuration 170, bucket 192, point 135, 2 stages 100, end 4
                                         # (601, at one lane a few constant or equal)
# The test-only broken build: d2 < r2, points exactly at the radius dropped (the co-verification
# must catch it).
verilate(arborist_rtl PREFIX Vbucket_datapath_leflip TOP_MODULE bucket_datapath TRACE_FST SOURCES ${_bu_sources}
         VERILATOR_ARGS ${_common_args} ${_bu_params} -GLE_FLIP=1)
verilate(arborist_rtl PREFIX Vbucket_datapath_slow TOP_MODULE bucket_datapath TRACE_FST SOURCES ${_bu_sources}
         VERILATOR_ARGS ${_common_args} -GDIMS_PER_CYCLE=${ARBORIST_RTL_BU_SLOW_DIMS_PER_CYCLE}
                        -GPOINT_II=${ARBORIST_RTL_BU_SLOW_POINT_II} -GPIPELINE=${ARBORIST_RTL_BU_SLOW_PIPELINE}
                        -GMAX_DIMS=${ARBORIST_RTL_BU_MAX_DIMS})
# The 2D Collision Detection Unit: its line buffer (accel.collision.line_bytes, the map memory's
# bank width) and stage cycles (accel.collision.{request,response,state_check,traversal_setup,
# cell_step}_cycles) are fixed when it is Verilated, to the chip's defaults.
set(ARBORIST_RTL_CDU_LINE_BYTES 8)
set(ARBORIST_RTL_CDU_REQUEST_CYCLES 1)
set(ARBORIST_RTL_CDU_RESPONSE_CYCLES 1)
set(ARBORIST_RTL_CDU_STATE_CHECK_CYCLES 1)
set(ARBORIST_RTL_CDU_SETUP_CYCLES 4)
set(ARBORIST_RTL_CDU_STEP_CYCLES 1)
# The test-only Slow build: the timing calibration's second point (a two-row line buffer too).
set(ARBORIST_RTL_CDU_SLOW_LINE_BYTES 16)
set(ARBORIST_RTL_CDU_SLOW_REQUEST_CYCLES 2)
set(ARBORIST_RTL_CDU_SLOW_RESPONSE_CYCLES 3)
set(ARBORIST_RTL_CDU_SLOW_STATE_CHECK_CYCLES 2)
set(ARBORIST_RTL_CDU_SLOW_SETUP_CYCLES 6)
set(ARBORIST_RTL_CDU_SLOW_STEP_CYCLES 2)
set(_cdu_sources ${CMAKE_CURRENT_SOURCE_DIR}/lib/arborist_fp64_pkg.sv
                 ${CMAKE_CURRENT_SOURCE_DIR}/toolbox/collision_unit_2d.sv)
set(_cdu_params -GLINE_BYTES=${ARBORIST_RTL_CDU_LINE_BYTES} -GREQUEST_CYCLES=${ARBORIST_RTL_CDU_REQUEST_CYCLES}
                -GRESPONSE_CYCLES=${ARBORIST_RTL_CDU_RESPONSE_CYCLES}
                -GSTATE_CHECK_CYCLES=${ARBORIST_RTL_CDU_STATE_CHECK_CYCLES}
                -GSETUP_CYCLES=${ARBORIST_RTL_CDU_SETUP_CYCLES} -GSTEP_CYCLES=${ARBORIST_RTL_CDU_STEP_CYCLES})
set(_cdu_slow_params -GLINE_BYTES=${ARBORIST_RTL_CDU_SLOW_LINE_BYTES}
                     -GREQUEST_CYCLES=${ARBORIST_RTL_CDU_SLOW_REQUEST_CYCLES}
                     -GRESPONSE_CYCLES=${ARBORIST_RTL_CDU_SLOW_RESPONSE_CYCLES}
                     -GSTATE_CHECK_CYCLES=${ARBORIST_RTL_CDU_SLOW_STATE_CHECK_CYCLES}
                     -GSETUP_CYCLES=${ARBORIST_RTL_CDU_SLOW_SETUP_CYCLES}
                     -GSTEP_CYCLES=${ARBORIST_RTL_CDU_SLOW_STEP_CYCLES})
target_sources(arborist_rtl PRIVATE transactors/src/collision_rtl.cpp)
target_link_libraries(arborist_rtl PUBLIC arborist_vp_collision)
foreach(v LINE_BYTES REQUEST_CYCLES RESPONSE_CYCLES STATE_CHECK_CYCLES SETUP_CYCLES STEP_CYCLES)
  target_compile_definitions(arborist_rtl PRIVATE ARBORIST_RTL_CDU_${v}=${ARBORIST_RTL_CDU_${v}}
                                                  ARBORIST_RTL_CDU_SLOW_${v}=${ARBORIST_RTL_CDU_SLOW_${v}})
endforeach()
verilate(arborist_rtl PREFIX Vcollision_unit_2d TOP_MODULE collision_unit_2d TRACE_FST SOURCES ${_cdu_sources}
         VERILATOR_ARGS ${_common_args} ${_cdu_params})
arborist_rtl_synth(BLOCK collision TOP collision_unit_2d AREA_BLOCK collision SOURCES ${_cdu_sources}
                   PARAMS ${_cdu_params} SYNTH_FLAGS -noshare
                   SMALL_PARAMS LINE_BYTES=2 SMALL_MIN_FLOPS 1100)  # the registers' 1,103 bits
# The test-only broken build: a corner crossed without its two side cells (the co-verification
# must catch it).
verilate(arborist_rtl PREFIX Vcollision_unit_2d_nosc TOP_MODULE collision_unit_2d TRACE_FST SOURCES ${_cdu_sources}
         VERILATOR_ARGS ${_common_args} ${_cdu_params} -GNO_SUPERCOVER=1)
verilate(arborist_rtl PREFIX Vcollision_unit_2d_slow TOP_MODULE collision_unit_2d TRACE_FST SOURCES ${_cdu_sources}
         VERILATOR_ARGS ${_common_args} ${_cdu_slow_params})
