# `arborist-vp sweep` (docs/sweep.md): resume after kill -9, --jobs 1 against --jobs 2, bad grids,
# a failing point, the install tree, and the Slurm backend on a real local Slurm (label slurm:
# slurm_cluster.sh starts munged, slurmctld and slurmd and stops them). All in the default suite.
set(VP $<TARGET_FILE:arborist-vp>)
set(EXPECT ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh)
set(D ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

function(sweep_test name script grid)
  add_test(NAME sweep.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${VP} ${D}/${grid} ${OUT}/${name})
  set_tests_properties(sweep.${name} PROPERTIES LABELS "sweep;${ARGN}" TIMEOUT 120)
endfunction()
sweep_test(resume_kill9 resume_kill9.sh small.toml)
sweep_test(jobs_identical jobs_identical.sh small.toml)
sweep_test(jobs_identical_zip jobs_identical.sh zip.json)
sweep_test(failing_point failing_point.sh failing.toml)
sweep_test(slurm_array slurm_array.sh small.toml slurm)
sweep_test(slurm_missing slurm_missing.sh small.toml slurm)
# The Slurm test starts daemons on this machine: one at a time.
set_tests_properties(sweep.slurm_array PROPERTIES RUN_SERIAL TRUE)

# A bad grid is refused before any point runs: the message names the key, exit 2, no store.
function(bad_grid name regex)
  add_test(NAME sweep.bad_grid.${name} COMMAND ${EXPECT} 2 "${regex}"
           sh -c "rm -rf ${OUT}/bad_${name} && ${VP} sweep ${D}/${name}.toml --store ${OUT}/bad_${name}; rc=$?; \
                  test ! -e ${OUT}/bad_${name} || echo 'a store was made'; exit $rc")
  set_tests_properties(sweep.bad_grid.${name} PROPERTIES LABELS sweep TIMEOUT 60
                       FAIL_REGULAR_EXPRESSION "a store was made")
endfunction()
bad_grid(unknown_param "error: grid .*: axes.accel.kd.search.top_tree_unit: unknown parameter 'accel.kd.search.top_tree_unit'.*did you mean accel.kd.search.top_tree_units")
bad_grid(bad_value "error: grid .*: axes.accel.kd.search.top_tree_units\\[1\\]: accel.kd.search.top_tree_units = \"many\": 'many' is not a valid value")
bad_grid(bad_zip "error: grid .*: zip\\[0\\]: the lists advance together and must have one length: seed has 3, samples has 2")
bad_grid(bad_planner "error: grid .*: axes.planner\\[1\\]: \"rrt\" is not one of fmt, arborist")

add_test(NAME sweep.help COMMAND ${EXPECT} 0 "usage: arborist-vp sweep .*GRID.*--store DIR.*--backend \\{local,slurm\\}"
         sh -c "${VP} sweep --help | tr '\\n' ' '")
add_test(NAME sweep.no_grid COMMAND ${EXPECT} 2 "the following arguments are required: GRID, --store" ${VP} sweep)
add_test(NAME sweep.wait_needs_slurm COMMAND ${EXPECT} 2 "--wait follows a Slurm array: it needs --backend slurm"
         ${VP} sweep ${D}/small.toml --store ${OUT}/wait --wait)
add_test(NAME sweep.listed_in_help COMMAND ${EXPECT} 0 "arborist-vp sweep GRID --store DIR" ${VP} --help)
# The install tree: arborist-vp finds the tool in share/arborist-vp/sweep/.
add_test(NAME sweep.install_tree COMMAND ${EXPECT} 0 "pending workload=2d-city planner=fmt seed=1 samples=1500"
         sh -c "rm -rf ${OUT}/inst && ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${OUT}/inst --component vp \
                >/dev/null && ${OUT}/inst/bin/arborist-vp sweep ${D}/small.toml --store ${OUT}/inst/store --dry-run")
set_tests_properties(sweep.help sweep.no_grid sweep.wait_needs_slurm sweep.listed_in_help sweep.install_tree
                     PROPERTIES LABELS sweep TIMEOUT 60)
