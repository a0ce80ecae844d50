# The `arborist` front end, run as a user runs it: bad input gives a clear message that names
# it and a non-zero exit; an unreachable goal is a "no path" result; results are byte-identical.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(ARB $<TARGET_FILE:arborist>)
# Results are read through the schema: arborist-json get FILE FIELD (docs/results.md).
set(AJ $<TARGET_FILE:arborist-json>)
set(ROUNDED "rounded_to_float32.samples rounded_to_float32.start rounded_to_float32.goal")

function(cli_test name rc regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${rc} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

cli_test(help 0 "usage:" ${ARB} --help)
cli_test(no_command 2 "usage:" ${ARB})
cli_test(plan_help 0 "usage:" ${ARB} plan --help)
set(COMMIT "\\(commit ([0-9a-f]+(-dirty)?|unknown)\\)")
cli_test(version 0 "^arborist ${PROJECT_VERSION} ${COMMIT}$" ${ARB} --version)
cli_test(plan_version 0 "^arborist ${PROJECT_VERSION} ${COMMIT}$" ${ARB} plan --version)
cli_test(unknown_option 2 "--frobnicate: unknown option" ${ARB} plan --frobnicate)
# The command line is parsed with Boost.Program_options from one table per subcommand: --help is
# printed from it (every option, the defaults, the exit codes), and its errors name the option.
help_test(cli.plan_help_table "${ARB} plan" "0 2 3" "--seed N \\(=1\\)" workload precision threads bucket-size
          compare-fmt json svg help version ${ARBORIST_PROBLEM_FLAGS} ${ARBORIST_PLANNER_FLAGS})
help_test(cli.workloads_help_table "${ARB} workloads" "0 2 3" "" help)
cli_test(help_lists_plan_table 0 "--planner NAME \\(=arborist\\).*exit codes:" sh -c "${ARB} --help | tr '\\n' ' '")
cli_test(workloads_unknown_option 2 "--frobnicate: unknown option of workloads" ${ARB} workloads --frobnicate)
cli_test(missing_value 2 "error: --seed: needs a value$" ${ARB} plan --samples 50 --seed)
cli_test(switch_takes_no_value 2 "error: --compare-fmt: takes no value$" ${ARB} plan --compare-fmt=yes)
cli_test(repeated_option 2 "error: --seed: given more than once" ${ARB} plan --seed 1 --seed 2)
cli_test(no_abbreviations 2 "error: --work: unknown option" ${ARB} plan --work 2d-maze)
cli_test(stray_word 2 "error: 2d-maze: unknown option" ${ARB} plan 2d-maze)
cli_test(bad_number 2 "error: --seed abc: not an integer$" ${ARB} plan --seed abc)
cli_test(name_equals_value 0 "samples +300 \\(seed 5\\)"
         ${ARB} plan --workload=2d-maze --samples=300 --seed=5 --planner=fmt)
cli_test(unknown_workload 2 "--workload 9d-moon: unknown workload" ${ARB} plan --workload 9d-moon)
cli_test(unknown_planner 2 "--planner rrt: unknown planner" ${ARB} plan --planner rrt)
cli_test(missing_map 2 "/no/such.map: cannot open" ${ARB} plan --map /no/such.map)
cli_test(truncated_map 2 "truncated.map: truncated: 8 rows announced, 2 found" ${ARB} plan --map ${DATA}/truncated.map)
cli_test(malformed_map 2 "malformed.map: malformed header" ${ARB} plan --map ${DATA}/malformed.map)
cli_test(start_blocked 2 "--start 3.5,2.5: lies in an obstacle" ${ARB} plan --map ${DATA}/walled.map --start 3.5,2.5 --samples 50)
cli_test(start_outside 2 "--start -5,3: lies outside the map" ${ARB} plan --start -5,3 --samples 50)
cli_test(goal_wrong_arity 2 "--goal 1,2,3: expected 2 comma-separated coordinates" ${ARB} plan --goal 1,2,3)
cli_test(zero_samples 2 "N = 0" ${ARB} plan --samples 0)
cli_test(binary_sample_file 2 "binary.samples: line 1: '[?]{4}abc' is not a finite number" ${ARB} plan --samples-in ${DATA}/binary.samples)
# Out of memory names the input being built and is bad input (exit 2), not an internal error.
# (AddressSanitizer reserves its shadow memory up front and cannot run under such a limit.)
if(NOT ARBORIST_SANITIZE)
  cli_test(out_of_memory_names_the_input 2 "arborist: error: --samples 50000000: out of memory"
           sh -c "ulimit -v 600000 && exec ${ARB} plan --workload 2d-maze --samples 50000000")
endif()
cli_test(one_sample 2 "--samples 1: the connection radius r_n is 0 for fewer than 2 samples" ${ARB} plan --samples 1)
cli_test(negative_beta 2 "--beta -0.5: must be non-negative" ${ARB} plan --beta -0.5 --samples 50)
cli_test(bad_precision 2 "--precision half: expected float64 or float32" ${ARB} plan --precision half --samples 50)
cli_test(bad_edge_check 2 "--edge-check discrete:x: the resolution must be a positive number" ${ARB} plan --edge-check discrete:x)
# Step resolutions: ceil(r / res) states per edge at most 2^20 (collision_semantics.hpp).
cli_test(edge_check_step_overflow 2 "--edge-check discrete:1e-300: .*limit of 1048576 .*--radius 100"
         ${ARB} plan --workload 2d-maze --map ${DATA}/wall16.map --planner fmt --radius 100 --edge-check discrete:1e-300)
cli_test(edge_check_too_fine 2 "--edge-check discrete:1e-12: .*limit of 1048576 .*--radius 100"
         ${ARB} plan --workload 2d-maze --map ${DATA}/wall16.map --planner fmt --radius 100 --edge-check discrete:1e-12)
cli_test(edge_check_too_fine_default_radius 2 "--edge-check discrete:1e-9: .*limit of 1048576 .*--radius default"
         ${ARB} plan --workload 2d-maze --samples 500 --edge-check discrete:1e-9)
cli_test(edge_check_at_the_limit 0 "no path between start and goal"
         ${ARB} plan --workload 2d-maze --map ${DATA}/wall16.map --planner fmt --samples 20 --radius 1
         --edge-check discrete:9.5367431640625e-07)
cli_test(edge_check_past_the_limit 2 "--edge-check discrete:9.5367e-07: .*limit of 1048576"
         ${ARB} plan --workload 2d-maze --map ${DATA}/wall16.map --planner fmt --samples 20 --radius 1
         --edge-check discrete:9.5367e-07)
if(TARGET arborist-vp)
  # 2^-40: a float32, so the chip would be handed it (and step for hours) if it were not refused.
  cli_test(vp_edge_check_too_fine 2 "--edge-check discrete:9.094947017729282e-13: .*limit of 1048576"
           $<TARGET_FILE:arborist-vp> run --workload 2d-maze --samples 500 --edge-check discrete:9.094947017729282e-13)
endif()
# A header announcing more cells than the file holds: refused before the grid is allocated
# (at most 65536 a side and 2^28 cells; the grid is allocated once the rows are read).
cli_test(huge_map_header 2 "huge_header.map: the header announces 65536 x 65536 = 4294967296 cells, more than the limit of 268435456"
         ${ARB} plan --map ${DATA}/huge_header.map)
cli_test(huge_arm_map_header 2 "huge_header_arm.txt: bad header: mapX x mapY = 65536 x 65536 = 4294967296 cells, more than the limit"
         ${ARB} plan --workload 5d-arm --map ${DATA}/huge_header_arm.txt)
cli_test(tall_map_header 2 "tall_header.map: truncated: 65536 rows announced, 0 found" ${ARB} plan --map ${DATA}/tall_header.map)
set_tests_properties(cli.huge_map_header cli.huge_arm_map_header cli.tall_map_header PROPERTIES TIMEOUT 5)
# Inputs that are directories: exit 2 naming them.
set(DIRS ${CMAKE_CURRENT_BINARY_DIR}/dirs)
file(MAKE_DIRECTORY ${DIRS}/octomap.bt ${DIRS}/grid.map ${DIRS}/samples.txt ${DIRS}/cfgs.txt ${DIRS}/scen.map.scen)
configure_file(${DATA}/walled.map ${DIRS}/scen.map COPYONLY)
cli_test(octomap_is_directory 2 "dirs/octomap.bt: is a directory" ${ARB} plan --workload 3d-drone --map ${DIRS}/octomap.bt)
cli_test(map_is_directory 2 "dirs/grid.map: is a directory" ${ARB} plan --map ${DIRS}/grid.map)
cli_test(arm_map_is_directory 2 "dirs/grid.map: is a directory" ${ARB} plan --workload 5d-arm --map ${DIRS}/grid.map)
cli_test(samples_in_is_directory 2 "dirs/samples.txt: is a directory" ${ARB} plan --samples-in ${DIRS}/samples.txt)
cli_test(cfgs_is_directory 2 "dirs/cfgs.txt: is a directory" ${ARB} plan --workload 5d-arm --cfgs ${DIRS}/cfgs.txt)
cli_test(scenario_is_directory 2 "dirs/scen.map.scen: is a directory" ${ARB} plan --map ${DIRS}/scen.map)
# A Moving AI header's numbers are whole numbers; no row after the announced ones.
cli_test(map_height_exponent 2 "height_1e308.map: malformed header, line 2: expected 'height N'"
         ${ARB} plan --map ${DATA}/height_1e308.map)
cli_test(map_height_fraction 2 "height_16.9.map: malformed header, line 2: expected 'height N'"
         ${ARB} plan --map ${DATA}/height_16.9.map)
cli_test(map_height_junk 2 "height_16abc.map: malformed header, line 2: expected 'height N'"
         ${ARB} plan --map ${DATA}/height_16abc.map)
cli_test(map_extra_row 2 "extra_row.map: line 21: unexpected data after the 16 announced rows"
         ${ARB} plan --map ${DATA}/extra_row.map)
# Every option and output path is checked before any work; outputs are written to a temporary
# file beside them and renamed at the end, so a refused run leaves nothing behind.
set(OUTS ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh)
function(cli_outputs_test name files rc regex)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/out_${name})
  add_test(NAME cli.${name} COMMAND ${OUTS} ${dir} "${files}" ${rc} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()
set(O ${CMAKE_CURRENT_BINARY_DIR})
cli_outputs_test(no_samples_out_on_bad_precision "" 2 "--precision float16: expected float64 or float32"
                 ${ARB} plan --samples 50 --samples-out ${O}/out_no_samples_out_on_bad_precision/s.txt --precision float16)
cli_outputs_test(no_samples_out_on_bad_threads "" 2 "--threads 0: must be in"
                 ${ARB} plan --samples 50 --samples-out ${O}/out_no_samples_out_on_bad_threads/s.txt --threads 0)
cli_outputs_test(no_json_on_bad_svg "" 2 "--svg .*/no/such/dir/p.svg: cannot write a file there"
                 ${ARB} plan --samples 50 --json ${O}/out_no_json_on_bad_svg/r.json --svg ${O}/no/such/dir/p.svg)
cli_outputs_test(no_outputs_on_bad_map "" 2 "/no/such.map: cannot open"
                 ${ARB} plan --map /no/such.map --samples-out ${O}/out_no_outputs_on_bad_map/s.txt
                 --json ${O}/out_no_outputs_on_bad_map/r.json)
cli_outputs_test(json_path_is_directory "" 2 "--json .*/out_json_path_is_directory: is a directory"
                 ${ARB} plan --samples 50 --json ${O}/out_json_path_is_directory)
cli_outputs_test(outputs_written "p.svg r.json s.txt" 0 "path cost"
                 ${ARB} plan --workload 2d-maze --samples 2000 --seed 2 --samples-out ${O}/out_outputs_written/s.txt
                 --json ${O}/out_outputs_written/r.json --svg ${O}/out_outputs_written/p.svg)
# Provenance (docs/results.md): a map file's FNV-1a hash (of tests/cli/data/wall16.map's bytes), no
# generator seed, no platform; the planner's own options; a generated map's generator and seed.
set(P1 ${ARB} plan --workload 2d-maze --map ${DATA}/wall16.map --samples 200 --planner fmt --seed 7
       --precision float32 --bucket-size 16 --json ${O}/prov1.json)
set(P2 ${ARB} plan --workload 2d-maze --map-seed 3 --samples 200 --json ${O}/prov2.json)
set(G1 provenance.tool provenance.problem.map_hash provenance.problem.map_seed provenance.platform
       provenance.problem.workload provenance.planner.name provenance.problem.seed provenance.planner.options)
set(G2 provenance.problem.map_generator provenance.problem.map_seed)
string(REPLACE ";" " " P1 "${P1}")
string(REPLACE ";" " " P2 "${P2}")
string(REPLACE ";" " " G1 "${G1}")
string(REPLACE ";" " " G2 "${G2}")
cli_test(provenance_of_a_plan 0 "^arborist fnv1a64:e35de35178bbcc44 null null 2d-maze fmt 7 \\{\"precision\": \
\"float32\", \"bucket_size\": \"16\"\\} generated maze [^ ]* 31-cell corridors \\(seed 3\\) 3 $"
         sh -c "${P1} >/dev/null && ${P2} >/dev/null && (${AJ} get ${O}/prov1.json ${G1} && ${AJ} get ${O}/prov2.json ${G2}) | tr '\\n' ' '")
# A start or goal read from a file is named by the file, its line and its entry.
cli_test(scenario_start_blocked 2 "scen_blocked.map.scen line 2 \\(scenario 0\\) start 3.5,2.5: lies in an obstacle"
         ${ARB} plan --map ${DATA}/scen_blocked.map --samples 50)
cli_test(cfgs_start_blocked 2 "arm_blocked_cfgs.txt line 5 \\(test 0\\) START 4.[0-9]+,.*: lies in an obstacle"
         ${ARB} plan --workload 5d-arm --cfgs ${DATA}/arm_blocked_cfgs.txt --samples 50)
# --samples has a documented bound (10^8), checked before anything is allocated.
cli_test(samples_huge 2 "--samples 18446744073709551615: must be in \\[0, 100000000\\]"
         ${ARB} plan --samples 18446744073709551615)
if(TARGET arborist-vp)
  cli_test(vp_samples_huge 2 "--samples 18446744073709551615: must be in \\[0, 100000000\\]"
           $<TARGET_FILE:arborist-vp> run --workload 2d-maze --samples 18446744073709551615)
endif()
# The missing-configurations hint names the option that exists.
string(REPEAT "0 " 49 _zeros)
string(REPEAT "${_zeros}0\n" 50 _rows)
file(WRITE ${DIRS}/arm50.txt "50\n50\n${_rows}")
cli_test(cfgs_missing_hint 2 "arm50_cfgs.txt: the arm start/goal configuration file does not exist \\(give one with --cfgs\\)"
         ${ARB} plan --workload 5d-arm --map ${DIRS}/arm50.txt)
# --precision float64 uses the given points exactly (--samples-out writes back the file's
# numbers); float32 rounds them and says so, on stdout and in the JSON.
set(FP ${DATA}/full_precision.samples)
set(FPO ${CMAKE_CURRENT_BINARY_DIR}/fp)
file(MAKE_DIRECTORY ${FPO})
cli_test(float64_points_exact 0 "same samples, rounded: 0 false false$"
         sh -c "rm -f ${FPO}/s64.txt ${FPO}/r64.json && $<TARGET_FILE:arborist> plan --map ${DATA}/walled.map --samples-in ${FP} \
                --start 0.30000000000000004,0.5 --precision float64 --samples-out ${FPO}/s64.txt --json ${FPO}/r64.json && \
                grep -v '^#' ${FP} > ${FPO}/a64 && grep -v '^#' ${FPO}/s64.txt > ${FPO}/b64 && cmp ${FPO}/a64 ${FPO}/b64 && \
                echo \"same samples, rounded: $(${AJ} get ${FPO}/r64.json ${ROUNDED} | tr '\\n' ' ' | sed 's/ $//')\"")
cli_test(float32_rounding_reported 0 "rounded +to float32 \\(--precision float32\\): 30 samples, the start$"
         ${ARB} plan --map ${DATA}/walled.map --samples-in ${FP} --start 0.30000000000000004,0.5 --precision float32)
cli_test(float32_rounding_in_json 0 "^rounded: 30 true false$"
         sh -c "rm -f ${FPO}/r32.json && $<TARGET_FILE:arborist> plan --map ${DATA}/walled.map --samples-in ${FP} \
                --start 0.30000000000000004,0.5 --precision float32 --json ${FPO}/r32.json && \
                echo \"rounded: $(${AJ} get ${FPO}/r32.json ${ROUNDED} | tr '\\n' ' ' | sed 's/ $//')\"")
cli_test(samples_wrong_dimension 2 "samples_3d.txt: line 1 has 3 coordinates, the workload has 2 dimensions"
         ${ARB} plan --samples-in ${DATA}/samples_3d.txt)
cli_test(unreachable_goal_is_no_path 0 "no path between start and goal"
         ${ARB} plan --map ${DATA}/walled.map --start 0.5,0.5 --goal 3.5,3.5 --samples 40 --radius 3)
foreach(p fmt arborist naive-split bfmt iafmt iabfmt)
  cli_test(plan_${p} 0 "path cost" ${ARB} plan --workload 2d-maze --planner ${p} --samples 3000 --seed 2)
endforeach()
cli_test(compare_fmt 0 "FMT\\* cost" ${ARB} plan --workload 2d-city --samples 4000 --compare-fmt)

add_test(NAME cli.deterministic_json
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_json.sh ${CMAKE_CURRENT_BINARY_DIR}/det
                 ${ARB} plan --workload 2d-city --planner arborist --samples 5000 --seed 4 --threads 2)
set_tests_properties(cli.deterministic_json PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "ARBORIST_JSON=${AJ}")

# The problem flags are one module (workloads/.../problem_flags.hpp) that both front ends use:
# each means the same to `arborist-vp run` as to `arborist plan`. The chip computes in float32,
# so the VP rounds the user's points as `arborist plan --precision float32` does.
if(TARGET arborist-vp)
  set(VP $<TARGET_FILE:arborist-vp>)
  set(SH ${CMAKE_CURRENT_BINARY_DIR}/shared)
  file(MAKE_DIRECTORY ${SH})
  # The same --samples-out file from both tools (and --map-seed reaches the VP's map: another
  # seed gives other samples).
  cli_test(vp_samples_out_same_as_plan 0 "same samples: 300"
           sh -c "rm -f ${SH}/a.txt ${SH}/b.txt ${SH}/c.txt && Q='--workload 2d-maze --seed 5 --samples 300' && \
                  ${ARB} plan $Q --map-seed 3 --planner fmt --samples-out ${SH}/a.txt >/dev/null && \
                  ${VP} run $Q --map-seed 3 --quiet --samples-out ${SH}/b.txt && \
                  ${VP} run $Q --map-seed 4 --quiet --samples-out ${SH}/c.txt && \
                  cmp ${SH}/a.txt ${SH}/b.txt && ! cmp -s ${SH}/a.txt ${SH}/c.txt && \
                  echo \"same samples: $(grep -vc '^#' ${SH}/b.txt)\"")
  # Samples read from a file: rounded to float32 by both, written back the same, reported.
  cli_test(vp_samples_in_rounded_as_plan 0 "same rounded samples"
           sh -c "rm -f ${SH}/r32.txt ${SH}/vp.txt && \
                  Q='--workload 2d-city --map ${DATA}/walled.map --samples-in ${FP}' && \
                  ${ARB} plan $Q --planner fmt --precision float32 --samples-out ${SH}/r32.txt >/dev/null && \
                  ${VP} run $Q --quiet --samples-out ${SH}/vp.txt && cmp ${SH}/r32.txt ${SH}/vp.txt && \
                  echo same rounded samples")
  cli_test(vp_rounding_reported 0 "rounded to float32 \\(the chip's format\\): 30 samples, the start$"
           ${VP} run --workload 2d-city --map ${DATA}/walled.map --samples-in ${FP} --start 0.30000000000000004,0.5)
  # The user's start, goal, configurations and radius are checked as arborist plan checks them.
  cli_test(vp_start_blocked 2 "error: --start 3.5,2.5: lies in an obstacle"
           ${VP} run --workload 2d-city --map ${DATA}/walled.map --start 3.5,2.5 --samples 50)
  cli_test(vp_goal_wrong_arity 2 "error: --goal 1,2,3: expected 2 comma-separated coordinates"
           ${VP} run --workload 2d-city --goal 1,2,3)
  cli_test(vp_cfgs_start_blocked 2 "arm_blocked_cfgs.txt line 5 \\(test 0\\) START 4.[0-9]+,.*: lies in an obstacle"
           ${VP} run --workload 5d-arm --cfgs ${DATA}/arm_blocked_cfgs.txt --samples 50)
  cli_test(vp_radius_positive 2 "error: --radius -1: must be positive" ${VP} run --workload 2d-maze --radius -1)
  cli_test(vp_edge_check_names_radius 2 "--edge-check discrete:1e-12: .*limit of 1048576 .*--radius 100"
           ${VP} run --workload 2d-maze --map ${DATA}/wall16.map --radius 100 --edge-check discrete:1e-12)
  # --radius is the chip's RADIUS: a radius shorter than any gap between the samples connects
  # nothing (the default r_n finds the path: chip.seed*, tests/vp/accel).
  cli_test(vp_radius_reaches_the_chip 0 "2d-maze: no path"
           ${VP} run --workload 2d-maze --samples 2000 --seed 2 --radius 0.001)
  cli_test(vp_samples_out_needs_workload 2 "--samples-out .*: writes a planning query's samples: it needs --workload"
           ${VP} run --firmware /no/such.elf --samples-out ${SH}/none.txt)
  # --rtl LIST|all: shorthand for --set accel.BLOCK.model=rtl; a block without RTL is refused,
  # naming those with RTL. --wave needs a block that runs its RTL.
  add_test(NAME cli.vp_rtl_is_set_model
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vp_rtl_flag.sh ${VP} ${AJ} ${CMAKE_CURRENT_BINARY_DIR}/rtl_flag arbiter)
  set_tests_properties(cli.vp_rtl_is_set_model PROPERTIES LABELS cli TIMEOUT 300)
  add_test(NAME cli.vp_rtl_is_set_model_tree
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vp_rtl_flag.sh ${VP} ${AJ} ${CMAKE_CURRENT_BINARY_DIR}/rtl_flag_tree tree)
  set_tests_properties(cli.vp_rtl_is_set_model_tree PROPERTIES LABELS cli TIMEOUT 300)
  cli_test(vp_rtl_tree_refuses_compare_cycles 2 "accel.tree.compare_cycles=2: the RTL Tree Unit heap is built with 1"
           ${VP} run --workload 2d-maze --samples 300 --rtl tree --set accel.tree.compare_cycles=2)
  cli_test(vp_rtl_unknown_block 2
           "error: --rtl arbiter,kd: 'kd' has no RTL \\(blocks with RTL: .*arbiter.*. or all\\)$"
           ${VP} run --workload 2d-maze --rtl arbiter,kd)
  cli_test(vp_rtl_min_connect_needs_the_cache 2
           "error: .*min_connect_rtl: accel.pqr.ncache.enabled=false: the RTL Min-Connect Unit takes the edge costs"
           ${VP} run --workload 2d-maze --samples 300 --preset asic-tigris --rtl min_connect)
  cli_test(vp_rtl_qf_refuses_filter_cycles 2
           "error: .*qf_rtl: accel.kd.hqd.filter_cycles=2: the RTL Query Filter is built with 1"
           ${VP} run --workload 2d-maze --samples 300 --set accel.kd.hqd.enabled=true
           --set accel.kd.hqd.filter_cycles=2 --rtl kd.hqd.qf)
  cli_test(vp_rtl_rob_refuses_another_ring 2
           "error: .*rob_0: accel.lpe.rob_bytes=256: the RTL reorder buffer is built with 16 entries"
           ${VP} run --workload 2d-maze --samples 300 --rtl lpe.rob --set accel.lpe.rob_bytes=256)
  cli_test(vp_rtl_bucket_datapath_refuses_dims_per_cycle 2
           "error: .*bu_rtl: accel.kd.search.dims_per_cycle=2: the RTL Bucket Unit datapath is built with 4"
           ${VP} run --workload 2d-maze --samples 300 --rtl kd.search.bucket_datapath
           --set accel.kd.search.dims_per_cycle=2)
  cli_test(vp_rtl_collision_refuses_other_cycles 2
           "error: .*collision_rtl: accel.collision.cell_step_cycles=2: the RTL Collision Detection Unit is built with 1"
           ${VP} run --workload 2d-maze --samples 300 --rtl collision --set accel.collision.cell_step_cycles=2)
  cli_test(vp_rtl_empty_name 2 "error: --rtl arbiter,: an empty block name \\(blocks with RTL: .*arbiter"
           ${VP} run --workload 2d-maze --rtl arbiter,)
  cli_test(vp_wave_needs_rtl 2
           "error: --wave ${SH}/none.fst: dumps the RTL blocks' signals, and no block runs its RTL: .*--rtl LIST\\|all"
           ${VP} run --workload 2d-maze --wave ${SH}/none.fst)
  cli_test(vp_wave_needs_fst 2 "error: --wave ${SH}/none.vcd: expected a file name ending in .fst"
           ${VP} run --workload 2d-maze --rtl arbiter --wave ${SH}/none.vcd)
endif()
