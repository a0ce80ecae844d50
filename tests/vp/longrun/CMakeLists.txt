# Long runs: the longrun firmware (firmware/apps/longrun) plans many queries back to back on
# one chip; each must equal its configuration's first run and a fresh chip's run, cycles
# included, and the host's memory must not grow with the number of queries.
set_property(DIRECTORY PROPERTY LABELS vp)
set(LR ${CMAKE_CURRENT_SOURCE_DIR}/longrun.sh)
set(VPX $<TARGET_FILE:arborist-vp>)
get_property(FW_DIR GLOBAL PROPERTY ARBORIST_FIRMWARE_DIR)
find_program(ARBORIST_RISCV_NM riscv64-unknown-elf-nm)
find_program(ARBORIST_RISCV_READELF riscv64-unknown-elf-readelf)
set(ELF ${FW_DIR}/longrun/longrun.elf)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# longrun_test(NAME MODE N [arborist-vp run options...])
function(longrun_test name mode n)
  add_test(NAME chip.longrun.${name}
           COMMAND ${LR} ${mode} ${VPX} ${ARBORIST_RISCV_NM} ${ARBORIST_RISCV_READELF} ${ELF} ${OUT}/${name} ${n} ${ARGN})
  set_tests_properties(chip.longrun.${name} PROPERTIES LABELS "chip" TIMEOUT 600)
endfunction()

# 200 queries on each preset, and on the full chip with its neighbour cache off.
longrun_test(run.default run 200)
longrun_test(run.tigris run 200 --preset asic-tigris)
longrun_test(run.tigris_pqr run 200 --preset asic-tigris+pqr)
longrun_test(run.no_neighbour_cache run 200 --set accel.pqr.ncache.enabled=false)
longrun_test(run.slow_memories run 200 --set accel.pqr.ncache.enabled=false --set accel.state_mem.read_latency=4
             --set accel.dma.burst_bytes=8)
# After 200 queries, each configuration as on a fresh chip.
longrun_test(fresh.default fresh 200)
longrun_test(fresh.tigris fresh 200 --preset asic-tigris)
longrun_test(fresh.no_neighbour_cache fresh 200 --set accel.pqr.ncache.enabled=false)
# Peak host memory over 800 and 3200 queries (about a minute each: label long too).
longrun_test(memory.default memory 800)
longrun_test(memory.tigris memory 800 --preset asic-tigris)
set_tests_properties(chip.longrun.memory.default chip.longrun.memory.tigris PROPERTIES LABELS "chip;long")
