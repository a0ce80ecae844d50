# The whole chip against the golden FMT* (float32): same samples, radius and map; the path
# (node sequence) and the cost must be equal bit for bit. Each run is its own process.
set_property(DIRECTORY PROPERTY LABELS vp)
set(CVG ${CMAKE_CURRENT_SOURCE_DIR}/chip_vs_golden.sh)
set(GOLD $<TARGET_FILE:arborist>)
set(VPX $<TARGET_FILE:arborist-vp>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)

function(chip_test name)
  add_test(NAME chip.${name} COMMAND ${CVG} ${GOLD} ${VPX} ${OUT} ${ARGN})
  set_tests_properties(chip.${name} PROPERTIES LABELS "chip" TIMEOUT 600)
endfunction()

# The five workloads at the paper's N (embedded generators), both presets.
foreach(wl 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
  if(wl MATCHES "^2d|^3d")
    set(n 20000)
  else()
    set(n 10000)
  endif()
  chip_test(${wl}.pqr ${wl} 1 ${n} --preset asic-tigris+pqr)
  chip_test(${wl}.tigris ${wl} 1 ${n} --preset asic-tigris)
endforeach()
# 20 random seeds, smaller N, spread over the workloads.
set(_wls 2d-city 2d-maze 3d-drone 5d-arm 7d-arm)
foreach(seed RANGE 2 21)
  math(EXPR k "${seed} % 5")
  list(GET _wls ${k} wl)
  chip_test(seed${seed}.${wl} ${wl} ${seed} 3000)
endforeach()
# Timing knobs change cycles, never results (and the capacities spill with their cost).
set(SW 2d-maze 7 4000)
chip_test(sweep.one_ttu_one_bu ${SW} --set accel.kd.ttus=1 --set accel.kd.bus=1)
chip_test(sweep.small_caches ${SW} --set accel.kd.top_cache.size=256 --set accel.kd.bucket_cache.size=256 --set accel.kd.top_cache.ways=1)
chip_test(sweep.point_banks_4 ${SW} --set accel.point_mem.banks=4 --set accel.pqr.bfifo.enabled=false)
chip_test(sweep.qid_serial ${SW} --set accel.pqr.qid.width=1 --set accel.minconn.units=1 --set accel.cd.units=1)
chip_test(sweep.slow_memories ${SW} --set accel.state_mem.read_latency=4 --set accel.point_mem.read_latency=3 --set accel.dma.burst_bytes=8)
chip_test(sweep.tiny_neighbour_cache ${SW} --set accel.pqr.ncache.size=256 --set accel.pqr.ncache.tags=2)
chip_test(capacity.heap_spills ${SW} --set accel.heap_mem.size=64)
chip_test(capacity.point_memory_spills ${SW} --set accel.point_mem.size=16K)
chip_test(sweep.quantum ${SW} --set core.quantum_ns=10)

# Errors in the status register, reported by the firmware (exit 1) with the code's name.
add_test(NAME chip.error.map_memory COMMAND ${EXPECT} 1 "CAPACITY_MAP_MEMORY" ${VPX} run --workload 2d-city --samples 500 --set accel.map_mem.size=64K)
add_test(NAME chip.error.state_table COMMAND ${EXPECT} 1 "CAPACITY_STATE_TABLE" ${VPX} run --workload 2d-city --samples 5000 --set accel.state_mem.size=16K)
add_test(NAME chip.start_while_busy COMMAND ${EXPECT} 0 "second START: START_WHILE_BUSY" ${VPX} run --workload 2d-city --samples 500 --plan-flags 2)
add_test(NAME chip.polling COMMAND ${EXPECT} 0 "plan: (path of|no path)" ${VPX} run --workload 2d-city --samples 500 --plan-flags 1)
add_test(NAME chip.params_preset COMMAND ${EXPECT} 0 "accel.pqr.ncache.enabled +false" ${VPX} params --preset asic-tigris)
add_test(NAME chip.unknown_preset COMMAND ${EXPECT} 2 "unknown preset" ${VPX} params --preset nope)
set_tests_properties(chip.error.map_memory chip.error.state_table chip.start_while_busy chip.polling chip.params_preset
                     chip.unknown_preset PROPERTIES LABELS "chip" TIMEOUT 120)
