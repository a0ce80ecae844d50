# The bad-input corpus (make_corpus.py wrote the files): every file of a format's folder is run
# through each tool that reads the format. Each must exit with 2, say what is wrong naming the
# file, and leave no --json / --samples-out output (outputs.sh: the output folder stays empty).
set(OUTS ${CMAKE_SOURCE_DIR}/tests/cli/outputs.sh)
set(ARB $<TARGET_FILE:arborist>)
set(VPX $<TARGET_FILE:arborist-vp>)
set(B ${CMAKE_CURRENT_BINARY_DIR})
get_property(FW_DIR GLOBAL PROPERTY ARBORIST_FIRMWARE_DIR)

# corpus_test(NAME FILE cmd...): @OUT@ in the command is the test's output folder; the message
# must name FILE (its file name) on the error line.
function(corpus_test name file)
  set(dir ${B}/out/${name})
  string(REPLACE "@OUT@" "${dir}" cmd "${ARGN}")
  get_filename_component(fname ${file} NAME)
  string(REGEX REPLACE "([][.+*?()^$|\\\\])" "\\\\\\1" re "${fname}")
  add_test(NAME corpus.${name} COMMAND ${OUTS} ${dir} "" 2 "error: .*${re}" ${cmd})
  set_tests_properties(corpus.${name} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

set(HOST_OUT --json @OUT@/r.json --samples-out @OUT@/s.txt)
set(VP_OUT --json @OUT@/r.json)
set(VP_PLAN_OUT --json @OUT@/r.json --samples-out @OUT@/s.txt)
# Maps: both front ends (the same loaders, each its own error path).
foreach(case "movingai_map;map;2d-city" "rtrbench_voxel;map;3d-drone" "octomap_bt;bt;3d-drone" "arm_map;txt;5d-arm")
  list(GET case 0 fmt)
  list(GET case 1 ext)
  list(GET case 2 wl)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${fmt}/*.${ext})
  foreach(f IN LISTS files)
    get_filename_component(n ${f} NAME)
    corpus_test(${fmt}.${n}.arborist ${f} ${ARB} plan --workload ${wl} --map ${f} --samples 50 ${HOST_OUT})
    corpus_test(${fmt}.${n}.vp ${f} ${VPX} run --workload ${wl} --map ${f} --samples 50 ${VP_PLAN_OUT})
  endforeach()
endforeach()
# Moving AI scenarios: read from <map>.scen beside a good map (base.map copied to <case>.map).
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/movingai_scen/*.scen)
foreach(f IN LISTS files)
  get_filename_component(n ${f} NAME)
  string(REGEX REPLACE "\\.scen$" "" m ${n})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/movingai_scen/base.map ${B}/scen/${m} COPYONLY)
  configure_file(${f} ${B}/scen/${n} COPYONLY)
  corpus_test(movingai_scen.${n}.arborist ${f} ${ARB} plan --workload 2d-city --map ${B}/scen/${m} --samples 50 ${HOST_OUT})
  corpus_test(movingai_scen.${n}.vp ${f} ${VPX} run --workload 2d-city --map ${B}/scen/${m} --samples 50
              ${VP_PLAN_OUT})
endforeach()
# Arm configurations: `--cfgs FILE` on both front ends; the chip's also reads <map>_cfgs.txt
# beside a good 6x6 map.
string(REPEAT "0 0 0 0 0 0\n" 6 _arm_rows)
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arm_cfgs/*.txt)
foreach(f IN LISTS files)
  get_filename_component(n ${f} NAME)
  get_filename_component(s ${f} NAME_WE)
  file(WRITE ${B}/arm/${s}.txt "6\n6\n${_arm_rows}")
  configure_file(${f} ${B}/arm/${s}_cfgs.txt COPYONLY)
  corpus_test(arm_cfgs.${n}.arborist ${f} ${ARB} plan --workload 5d-arm --cfgs ${f} --samples 50 ${HOST_OUT})
  corpus_test(arm_cfgs.${n}.vp ${B}/arm/${s}_cfgs.txt ${VPX} run --workload 5d-arm --map ${B}/arm/${s}.txt --samples 50
              ${VP_PLAN_OUT})
  corpus_test(arm_cfgs.${n}.vp_cfgs ${f} ${VPX} run --workload 5d-arm --cfgs ${f} --samples 50 ${VP_PLAN_OUT})
endforeach()
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/samples/*.samples)
foreach(f IN LISTS files)
  get_filename_component(n ${f} NAME)
  corpus_test(samples.${n}.arborist ${f} ${ARB} plan --workload 2d-city --samples-in ${f} ${HOST_OUT})
  corpus_test(samples.${n}.vp ${f} ${VPX} run --workload 2d-city --samples-in ${f} ${VP_PLAN_OUT})
endforeach()
# The chip's own inputs: VP config files and ELF images.
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vp_config/*.cfg)
foreach(f IN LISTS files)
  get_filename_component(n ${f} NAME)
  corpus_test(vp_config.${n} ${f} ${VPX} run --firmware ${FW_DIR}/hello/hello.elf --config ${f} ${VP_OUT})
endforeach()
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/elf/*.elf)
foreach(f IN LISTS files)
  get_filename_component(n ${f} NAME)
  corpus_test(elf.${n} ${f} ${VPX} run --firmware ${f} --max-time 1ms ${VP_OUT})
endforeach()

# Out-of-range ids: a scenario or test index beyond the file's, named with the file.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/movingai_scen/base.map ${B}/ids/one.map COPYONLY)
file(WRITE ${B}/ids/one.map.scen "version 1\n0\tone.map\t8\t8\t1\t1\t6\t6\t7.0\n")
file(WRITE ${B}/ids/arm.txt "6\n6\n${_arm_rows}")
file(WRITE ${B}/ids/arm_cfgs.txt "DOF = 5\nLINK_LENGTH = 10\nNUM_TESTS = 1\nSTART:\n1 1 1 1 1\nGOAL:\n2 2 2 2 2\n")
foreach(k 1 1073741824)
  corpus_test(ids.scenario_${k}.arborist ${B}/ids/one.map.scen ${ARB} plan --workload 2d-city --map ${B}/ids/one.map
              --scenario ${k} --samples 50 ${HOST_OUT})
  corpus_test(ids.scenario_${k}.vp ${B}/ids/one.map.scen ${VPX} run --workload 2d-city --map ${B}/ids/one.map
              --scenario ${k} --samples 50 ${VP_PLAN_OUT})
  corpus_test(ids.arm_test_${k}.arborist ${B}/ids/arm_cfgs.txt ${ARB} plan --workload 5d-arm --map ${B}/ids/arm.txt
              --scenario ${k} --samples 50 ${HOST_OUT})
  corpus_test(ids.arm_test_${k}.vp ${B}/ids/arm_cfgs.txt ${VPX} run --workload 5d-arm --map ${B}/ids/arm.txt
              --scenario ${k} --samples 50 ${VP_PLAN_OUT})
endforeach()

# Bad --set values for every parameter type of `arborist-vp params` (count, bytes, cycles, bool,
# ns, Hz, address, bits, entries, points, text): exit 2 naming the parameter, no JSON written.
set(_set_cases
    "count|accel.kd.search.top_tree_units|abc -1 1.5 0 1025 99999999999999999999 0x"
    "bytes|accel.heap_mem.size|1.5K -4 1e999 99999999999G 4Q 2G 1KK"
    "cycles|accel.kd.search.dispatch_cycles|nan 65537 -1 3.5 inf"
    "bool|core.dmi|maybe 2 yes TRUE"
    "ns|core.quantum_ns|inf -5 0 1e10 soon nan"
    "Hz|accel.clock_hz|0 1e999 nan 5e10 fast -5e8"
    "address|core.boot_pc|0x100000000 -1 0xZZ 1.5"
    "bits|accel.split.lzr_bits_per_cycle|abc 0 4294967296 nan"
    "entries|accel.pqr.bfifo.threshold|65537 x 0"
    "points|accel.kd.bucket_size|1.5 0 -3"
    "text|platform.ram.interleave|blocky 0"
    "text|platform.uart.output|/no/such/dir/u.txt")
foreach(case IN LISTS _set_cases)
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 type)
  list(GET case 1 param)
  list(GET case 2 values)
  string(REPLACE " " ";" values "${values}")
  string(REGEX REPLACE "([][.+*?()^$|\\\\])" "\\\\\\1" re "${param}")
  set(k 0)
  foreach(v IN LISTS values)
    set(dir ${B}/out/set.${type}.${param}.${k})
    add_test(NAME corpus.set.${type}.${param}.${k}
             COMMAND ${OUTS} ${dir} "" 2 "error: .*${re}"
                     ${VPX} run --workload 2d-maze --samples 300 --set ${param}=${v} --json ${dir}/r.json)
    set_tests_properties(corpus.set.${type}.${param}.${k} PROPERTIES LABELS cli TIMEOUT 60)
    math(EXPR k "${k} + 1")
  endforeach()
endforeach()
# An empty value.
add_test(NAME corpus.set.empty_value COMMAND ${OUTS} ${B}/out/set.empty "" 2
         "--set accel.kd.search.top_tree_units=: '' is not a valid value"
         ${VPX} run --workload 2d-maze --samples 300 --set accel.kd.search.top_tree_units= --json ${B}/out/set.empty/r.json)
set_tests_properties(corpus.set.empty_value PROPERTIES LABELS cli TIMEOUT 60)
# Messages show what is wrong readably: a binary line as printable characters, a parameter's
# own problem in full.
add_test(NAME corpus.message.binary_config_printable
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 2 "binary\\.cfg:1: expected name=value, got '[ -~]+'$"
                 ${VPX} run --firmware ${FW_DIR}/hello/hello.elf --config ${CMAKE_CURRENT_SOURCE_DIR}/vp_config/binary.cfg)
add_test(NAME corpus.message.bytes_suffix_in_full
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 2
                 "'1\\.5K' is not a valid value for accel\\.heap_mem\\.size \\(bytes, an integer\\): not an integer \\(suffixes: K, M, G\\)$"
                 ${VPX} run --firmware ${FW_DIR}/hello/hello.elf --set accel.heap_mem.size=1.5K)
set_tests_properties(corpus.message.binary_config_printable corpus.message.bytes_suffix_in_full PROPERTIES LABELS cli TIMEOUT 60)
