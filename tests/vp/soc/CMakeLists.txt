# The platform as a user runs it: firmware images built by the normal build, run on
# `arborist-vp`; exit codes, UART output, bad input, speed switches that must not change
# timing, and a gdb-multiarch session.
set_property(DIRECTORY PROPERTY LABELS vp)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(VP $<TARGET_FILE:arborist-vp>)
# Results are read through the schema: arborist-json get FILE FIELD (docs/results.md).
set(AJ $<TARGET_FILE:arborist-json>)
get_property(FW_DIR GLOBAL PROPERTY ARBORIST_FIRMWARE_DIR)
set(FW ${FW_DIR})

function(vp_test name rc regex)
  add_test(NAME vp.${name} COMMAND ${EXPECT} ${rc} ${regex} ${ARGN})
  set_tests_properties(vp.${name} PROPERTIES LABELS "vp" TIMEOUT 120)
endfunction()

vp_test(help 0 "usage:" ${VP} --help)
vp_test(run_help 0 "usage: arborist-vp run" ${VP} run --help)
vp_test(run_help_after_options 0 "--max-time T" ${VP} run --firmware /no/such.elf -h)
vp_test(params_help 0 "usage: arborist-vp params" ${VP} params --help)
vp_test(presets_help 0 "usage: arborist-vp presets" ${VP} presets --help)
vp_test(version 0 "^arborist-vp [0-9]+\\.[0-9]+\\.[0-9]+ \\(SystemC [^,]*, commit ([0-9a-f]+(-dirty)?|unknown)\\)" ${VP} --version)
vp_test(unknown_run_option 2 "--frobnicate: unknown option of run" ${VP} run --frobnicate)
vp_test(unknown_params_option 2 "--frobnicate: unknown option of params" ${VP} params --frobnicate)
vp_test(unknown_presets_option 2 "--frobnicate: unknown option of presets" ${VP} presets --frobnicate)
vp_test(run_missing_value 2 "error: --max-time: needs a value$" ${VP} run --firmware ${FW}/hello/hello.elf --max-time)
vp_test(run_bad_seed 2 "error: --seed abc: not an integer$" ${VP} run --workload 2d-maze --seed abc)
vp_test(run_quiet_takes_no_value 2 "error: --quiet: takes no value$"
        ${VP} run --firmware ${FW}/hello/hello.elf --quiet=1)
# --help is printed from the table the parser uses: every option, a default, the exit codes (kExit*).
help_test(vp.run_help_table "${VP} run" "0 1 2 3 4 5 6 7" "--planner NAME \\(=fmt\\)" firmware set config preset
          max-instructions max-time json baseline trace rtl wave timeline gdb quiet log-level help workload svg plan-flags
          kd-build hqd-sets discard lookahead
          ${ARBORIST_PROBLEM_FLAGS} ${ARBORIST_PLANNER_FLAGS})
help_test(vp.params_help_table "${VP} params" "0 2" "" preset set config format help)
help_test(vp.presets_help_table "${VP} presets" "0 2" "" help)
# --set and --config apply in command-line order, after every --preset: the last one given wins.
set(_L platform.ram.read_latency)
set(_J ${CMAKE_CURRENT_BINARY_DIR}/order)
vp_test(set_and_config_in_order 0 "applied in order"
        sh -c "mkdir -p ${_J} && printf '${_L} = 5\\n' > ${_J}/lat5.cfg && H='${FW}/hello/hello.elf --quiet' && \
               ${VP} run --firmware $H --set ${_L}=3 --config ${_J}/lat5.cfg --set ${_L}=7 --json ${_J}/1.json && \
               ${VP} run --firmware $H --set ${_L}=7 --json ${_J}/2.json && \
               ${VP} run --firmware $H --set ${_L}=7 --config ${_J}/lat5.cfg --json ${_J}/3.json && \
               ${VP} run --firmware $H --set ${_L}=5 --json ${_J}/4.json && \
               cmp ${_J}/1.json ${_J}/2.json && cmp ${_J}/3.json ${_J}/4.json && \
               ! cmp -s ${_J}/1.json ${_J}/3.json && \
               echo applied in order")
vp_test(params 0 "platform.ram.size +67108864" ${VP} params)
# The whole listing, default and per preset, against the recorded one (params_listing.sh): the
# blocks declare their own parameters and the accelerator composes them, so a name, default,
# range or position that moves by accident shows here.
set(PL ${CMAKE_CURRENT_SOURCE_DIR}/params_listing.sh)
add_test(NAME vp.params_listing.default COMMAND ${PL} ${VP} default)
set_tests_properties(vp.params_listing.default PROPERTIES LABELS "vp" TIMEOUT 60)
foreach(preset asic-tigris asic-tigris+pqr asic-tigris+pqr+toolbox arborist-accel)
  add_test(NAME vp.params_listing.${preset} COMMAND ${PL} ${VP} ${preset} --preset ${preset})
  set_tests_properties(vp.params_listing.${preset} PROPERTIES LABELS "vp" TIMEOUT 60)
endforeach()
vp_test(hello 0 "hello from arborist firmware" ${VP} run --firmware ${FW}/hello/hello.elf)
# The firmware's exit code is reported, never passed on as the process's exit code (the VP's own
# outcomes, 2 to 6, would collide with it): 0 when it exits with 0, else 1.
vp_test(fail_exit_code 1 "fail.elf, firmware exit code 3, exit code 1" ${VP} run --firmware ${FW}/fail/fail.elf)
vp_test(firmware_code_2_is_not_bad_input 1 "plan.elf, firmware exit code 2, exit code 1" ${VP} run --firmware ${FW}/plan/plan.elf)
vp_test(json_firmware_exit_code 0 "^3 1 false exited$"
        sh -c "${VP} run --firmware ${FW}/fail/fail.elf --json $1 || \
               ${AJ} get $1 firmware_exit_code exit_code success outcome | tr '\\n' ' ' | sed 's/ $//'"
        sh ${CMAKE_CURRENT_BINARY_DIR}/fail.json)
# The JSON is valid whatever the firmware's path holds (a space, a quote, a backslash).
set(ODD "${CMAKE_CURRENT_BINARY_DIR}/odd \"na\\me\"")
vp_test(json_firmware_path_escaped 0 "^ok$"
        sh -c "mkdir -p \"$1\" && cp ${FW}/hello/hello.elf \"$1/h.elf\" && \
               ${VP} run --firmware \"$1/h.elf\" --json \"$1/r.json\" && \
               test \"$(${AJ} get \"$1/r.json\" firmware)\" = \"$1/h.elf\" && echo ok" sh "${ODD}")
vp_test(timer_irq_wfi 0 "exit code 0" ${VP} run --firmware ${FW}/timer_irq/timer_irq.elf)
vp_test(ecall_from_user 0 "exit code 0" ${VP} run --firmware ${FW}/ecall_user/ecall_user.elf)
vp_test(semihosting 0 "hello" ${VP} run --firmware ${FW}/semihost_hello/semihost_hello.elf)
vp_test(loop_checksum 0 "exit code 0" ${VP} run --firmware ${FW}/loop_bench/loop_bench.elf)
vp_test(illegal_without_handler 3 "illegal instruction 0x[0-9a-f]+ at pc 0x8" ${VP} run --firmware ${FW}/illegal/illegal.elf)
vp_test(max_instructions 4 "stopped after 1000 instructions" ${VP} run --firmware ${FW}/loop_bench/loop_bench.elf --max-instructions 1000)
# Firmware that writes minstret does not move the simulator's own count of retired instructions.
vp_test(max_instructions_ignores_minstret_writes 4 "stopped after 5000 instructions"
        ${VP} run --firmware ${FW}/minstret_write/minstret_write.elf --max-instructions 5000)
vp_test(summary_counts_retired_instructions 0 " [0-9]{4,6} instructions, "
        ${VP} run --firmware ${FW}/minstret_write/minstret_write.elf)
# A run that sleeps in WFI gives the core's speed while awake and says how much it slept; a run
# stopped before its query ended says so instead of printing a result.
vp_test(mips_leaves_out_wfi 0 "[0-9]+\\.[0-9] MIPS awake. asleep in wfi [0-9.]+% of the cycles"
        ${VP} run --firmware ${FW}/timer_irq/timer_irq.elf)
vp_test(unfinished_query_says_so 5 "2d-city: the query did not finish \\(UNFINISHED\\)"
        ${VP} run --workload 2d-city --samples 3000 --max-time 1ms)
# Stopped mid-query, the summary and the JSON give the cycles the accelerator ran so far (3 ms
# at 500 MHz, less the firmware's set-up), not 0.
vp_test(unfinished_query_reports_cycles_so_far 5 "UNFINISHED\\), 14[0-9]{5} accelerator cycles so far \\(2\\.9"
        ${VP} run --workload 2d-maze --samples 3000 --edge-check discrete:0.0078125 --max-time 3ms)
vp_test(unfinished_query_json_cycles 0 "\"cycles\": 14[0-9]{5},"
        sh -c "${VP} run --workload 2d-maze --samples 3000 --edge-check discrete:0.0078125 --max-time 3ms --quiet --json ${CMAKE_CURRENT_BINARY_DIR}/unfinished.json || cat ${CMAKE_CURRENT_BINARY_DIR}/unfinished.json")
vp_test(max_time 5 "--max-time" ${VP} run --firmware ${FW}/loop_bench/loop_bench.elf --max-time 20us)
vp_test(missing_elf 2 "/no/such.elf" ${VP} run --firmware /no/such.elf)
vp_test(not_riscv_elf 2 "ELF64" ${VP} run --firmware $<TARGET_FILE:arborist>)
vp_test(truncated_elf 2 "truncated" sh -c "head -c 300 ${FW}/hello/hello.elf > ${CMAKE_CURRENT_BINARY_DIR}/truncated.elf && ${VP} run --firmware ${CMAKE_CURRENT_BINARY_DIR}/truncated.elf")
# ELFs the core could only fault or hang on are refused at load, naming the file and the problem.
find_program(ARBORIST_RISCV_OBJCOPY riscv64-unknown-elf-objcopy)
find_program(ARBORIST_RISCV_NM riscv64-unknown-elf-nm)
if(ARBORIST_RISCV_OBJCOPY AND ARBORIST_RISCV_NM)
  set(_bad ${CMAKE_CURRENT_SOURCE_DIR}/bad_elf.sh ${ARBORIST_RISCV_OBJCOPY} ${ARBORIST_RISCV_NM} ${FW}/hello/hello.elf)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/bad_elf)
  foreach(case "tohost_outside;the tohost symbol at 0x10000000 lies outside memory"
               "tohost_misaligned;the tohost symbol at 0x8[0-9a-f]+ is not 4-byte aligned"
               "odd_entry;the entry point 0x80000001 is odd"
               "entry_outside;the entry point 0x10000000 lies outside memory"
               "no_load;no loadable segment")
    list(GET case 0 kind)
    list(GET case 1 regex)
    add_test(NAME vp.elf_refused.${kind}
             COMMAND sh -c "\"$0\" \"$@\" && exec ${EXPECT} 2 \"${kind}.elf: ${regex}\" ${VP} run --firmware ${_out}/${kind}.elf"
                     ${_bad} ${_out}/${kind}.elf ${kind})
    set_tests_properties(vp.elf_refused.${kind} PROPERTIES LABELS "vp" TIMEOUT 60)
  endforeach()
endif()
vp_test(image_outside_memory 2 "does not fit" ${VP} run --firmware ${FW}/hello/hello.elf --set platform.ram.size=8K)
vp_test(unknown_parameter 2 "unknown parameter 'core.nope'" ${VP} run --firmware ${FW}/hello/hello.elf --set core.nope=1)
vp_test(bad_parameter_value 2 "not a valid value for core.quantum_ns" ${VP} run --firmware ${FW}/hello/hello.elf --set core.quantum_ns=soon)
# Every count and size has an upper bound, listed by params and checked before anything is built;
# numbers that do not fit are refused, never wrapped.
vp_test(params_list_bounds 0 "accel.point_mem.ports +1 +\\[count 1..16\\]" ${VP} params)
vp_test(param_bound.ports_product_wraps 2 "--set accel.point_mem.ports=134217728: '134217728' is out of range: accel.point_mem.ports takes 1..16"
        ${VP} run --workload 2d-maze --samples 300 --set accel.point_mem.ports=134217728)
vp_test(param_bound.ports 2 "accel.point_mem.ports takes 1..16" ${VP} run --workload 2d-maze --samples 300 --set accel.point_mem.ports=1000000)
vp_test(param_bound.banks 2 "accel.map_mem.banks takes 1..1024" ${VP} run --workload 2d-maze --samples 300 --set accel.map_mem.banks=65536)
vp_test(param_bound.units 2 "accel.collision.units takes 1..1024" ${VP} run --workload 2d-maze --samples 300 --set accel.collision.units=16777216)
vp_test(param_bound.cycles_beyond_32_bits 2 "core.cycles.jump takes 0..65536"
        ${VP} run --firmware ${FW}/hello/hello.elf --set core.cycles.jump=4294967296)
# The ranges the listing shows are the ones enforced, in the one format: no parameter without a
# listed range, none refused inside its listed range by a check of its own.
vp_test(params_list_lzr_range 0 "accel.split.lzr_bits_per_cycle +64 +\\[bits 1..16777216\\]" ${VP} params)
vp_test(param_bound.lzr_bits 2 "--set accel.split.lzr_bits_per_cycle=0: '0' is out of range: accel.split.lzr_bits_per_cycle takes 1..16777216 \\(bits\\)"
        ${VP} run --workload 2d-maze --samples 300 --set accel.split.lzr_bits_per_cycle=0)
vp_test(param_bound.tree_units 2 "accel.tree.units takes 1..255" ${VP} run --workload 2d-maze --samples 300 --set accel.tree.units=256)
add_test(NAME vp.param_ranges_are_the_listed_ones COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/param_ranges.sh ${VP})
set_tests_properties(vp.param_ranges_are_the_listed_ones PROPERTIES LABELS "vp" TIMEOUT 300)
vp_test(param_suffix_overflow 2 "platform.ram.size=99999999999G: '99999999999G' is not a valid value for platform.ram.size .*does not fit in 64 bits"
        ${VP} run --firmware ${FW}/hello/hello.elf --set platform.ram.size=99999999999G)
vp_test(clock_names_the_parameter 2 "--set core.clock_hz=1e30: '1e30' is out of range: core.clock_hz takes"
        ${VP} run --firmware ${FW}/hello/hello.elf --set core.clock_hz=1e30)
# A sample count under the documented bound that this host cannot hold (address space limited
# to 600 MB for the test: 50M 2-D samples need 800 MB) is named, not an unnamed bad_alloc.
# (AddressSanitizer reserves its shadow memory up front and cannot run under such a limit.)
if(NOT ARBORIST_SANITIZE)
  vp_test(out_of_memory_names_the_input 2 "--samples 50000000: out of memory"
          sh -c "ulimit -v 600000 && exec $<TARGET_FILE:arborist-vp> run --workload 2d-maze --samples 50000000")
endif()
vp_test(samples_beyond_the_bound 2 "--samples 400000000000000: must be in \\[0, 100000000\\]"
        ${VP} run --workload 2d-maze --samples 400000000000000)
vp_test(config_directory 2 "/: is a directory, not a config file" ${VP} run --firmware ${FW}/hello/hello.elf --config ${CMAKE_CURRENT_BINARY_DIR}/)
vp_test(max_time_below_resolution 2 "--max-time 1e-15s: below the time resolution"
        ${VP} run --firmware ${FW}/loop_bench/loop_bench.elf --max-time 1e-15s)
vp_test(max_time_beyond_range 2 "--max-time 1e30s: beyond the longest simulated time"
        ${VP} run --firmware ${FW}/loop_bench/loop_bench.elf --max-time 1e30s)
vp_test(max_instructions_beyond_64_bits 2 "--max-instructions 99999999999999999999: expected a positive integer"
        ${VP} run --firmware ${FW}/hello/hello.elf --max-instructions 99999999999999999999)
vp_test(config_file 0 "hello from arborist firmware" sh -c "printf 'core.dmi = false  # slow path\\nplatform.ram.read_latency = 2\\n' > ${CMAKE_CURRENT_BINARY_DIR}/vp.cfg && ${VP} run --firmware ${FW}/hello/hello.elf --config ${CMAKE_CURRENT_BINARY_DIR}/vp.cfg")
vp_test(vcd_trace 0 "mtip" sh -c "${VP} run --firmware ${FW}/timer_irq/timer_irq.elf --trace ${CMAKE_CURRENT_BINARY_DIR}/t.vcd >/dev/null && grep -m3 -E 'mtip|wfi' ${CMAKE_CURRENT_BINARY_DIR}/t.vcd")

add_test(NAME vp.outputs_checked_first_and_written_whole
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh ${VP} ${CMAKE_CURRENT_BINARY_DIR}/outputs ${FW}/hello/hello.elf)
set_tests_properties(vp.outputs_checked_first_and_written_whole PROPERTIES LABELS "vp" TIMEOUT 120)

# Provenance: every chip result records it, and a query runs again from it to the same result;
# params --format cfg reads back through --config to the same configuration.
add_test(NAME vp.provenance_reproduces
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/provenance.sh ${VP} ${AJ} ${CMAKE_CURRENT_BINARY_DIR}/provenance
                 ${FW}/hello/hello.elf)
add_test(NAME vp.params_cfg_round_trip
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/params_cfg.sh ${VP} ${AJ} ${CMAKE_CURRENT_BINARY_DIR}/params_cfg
                 ${FW}/hello/hello.elf)
set_tests_properties(vp.provenance_reproduces vp.params_cfg_round_trip PROPERTIES LABELS "vp" TIMEOUT 120)

add_test(NAME vp.log_levels COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/log_levels.sh ${VP} ${FW}/hello/hello.elf)
set_tests_properties(vp.log_levels PROPERTIES LABELS "vp" TIMEOUT 120)

# DMI and the quantum change the speed, never the simulated time or the cycle counts.
foreach(app timer_irq hello)
  add_test(NAME vp.dmi_quantum_invariance.${app}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_timing.sh ${VP} ${FW}/${app}/${app}.elf
                   "core.dmi=true core.quantum_ns=1000" "core.dmi=false core.quantum_ns=1000"
                   "core.dmi=true core.quantum_ns=1" "core.dmi=false core.quantum_ns=1"
                   "core.dmi=true core.quantum_ns=100000")
  set_tests_properties(vp.dmi_quantum_invariance.${app} PROPERTIES LABELS "vp" TIMEOUT 300)
endforeach()

add_test(NAME vp.gdb_session COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_session.sh ${VP} ${FW}/gdb_target/gdb_target.elf)
set_tests_properties(vp.gdb_session PROPERTIES ENVIRONMENT "ARBORIST_JSON=${AJ}" LABELS "vp" TIMEOUT 120)
# The CSRs, watchpoints, monitor commands and sessions after a detach, with gdb-multiarch.
add_test(NAME vp.gdb_csrs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_csrs.sh ${VP} ${FW}/timer_irq/timer_irq.elf)
set_tests_properties(vp.gdb_csrs PROPERTIES LABELS "vp" TIMEOUT 120)
add_test(NAME vp.gdb_watchpoints COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_watch.sh ${VP} ${FW}/gdb_target/gdb_target.elf)
set_tests_properties(vp.gdb_watchpoints PROPERTIES ENVIRONMENT "ARBORIST_JSON=${AJ}" LABELS "vp" TIMEOUT 300)
add_test(NAME vp.gdb_monitor
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_monitor.sh ${VP} ${FW}/plan/plan.elf
                 ${CMAKE_SOURCE_DIR}/vp/regmap/arborist_regs.def)
set_tests_properties(vp.gdb_monitor PROPERTIES ENVIRONMENT "ARBORIST_JSON=${AJ}" LABELS "vp" TIMEOUT 180)
add_test(NAME vp.gdb_sessions_after_a_detach
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_reattach.sh ${VP} ${FW}/loop_bench/loop_bench.elf)
set_tests_properties(vp.gdb_sessions_after_a_detach PROPERTIES ENVIRONMENT "ARBORIST_JSON=${AJ}" LABELS "vp"
                     TIMEOUT 180)
# Single-stepping the firmware while an accelerator query runs.
add_test(NAME vp.gdb_steps_while_the_accelerator_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gdb_busy_step.sh ${VP} ${FW}/plan/plan.elf ${CMAKE_SOURCE_DIR}/firmware/apps/plan/main.cpp)
set_tests_properties(vp.gdb_steps_while_the_accelerator_runs PROPERTIES LABELS "vp" TIMEOUT 180)

# Config-file parsing on its own (the parameter set, no SoC).
arborist_test(vp_params_test SOURCES params_test.cpp LIBS arborist_vp_soc LABELS unit TIMEOUT 60)
# The timeline recorder on its own (--timeline's trace text and file; chip.timeline runs the chip).
arborist_test(vp_timeline_test SOURCES timeline_test.cpp LIBS arborist_vp_common LABELS unit TIMEOUT 60)
