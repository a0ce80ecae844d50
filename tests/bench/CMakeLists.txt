# planner_bench: times the golden planners side by side with OMPL's FMT* (a plain program,
# not a test). Without OMPL it builds and runs the OMPL rows as "not available".
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE arborist_host arborist_warnings)
if(TARGET arborist_ompl_iface)
  # The OMPL bridge is shared with the equivalence tests.
  target_include_directories(planner_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ompl)
  target_link_libraries(planner_bench PRIVATE arborist_ompl_iface)
  target_compile_definitions(planner_bench PRIVATE ARBORIST_BENCH_OMPL=1)
endif()

# The benchmark's OMPL log, read by OMPL's ompl_benchmark_statistics (ompl-demos) into SQLite.
find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
if(NOT OMPL_BENCHMARK_STATISTICS)
  set(OMPL_BENCHMARK_STATISTICS /usr/bin/ompl_benchmark_statistics)  # the test says it is missing
endif()
set(OMPL_LOG_PLANNERS golden_fmt golden_bfmt)
if(TARGET arborist_ompl_iface)
  list(APPEND OMPL_LOG_PLANNERS ompl_FMT ompl_FMT_collision_cache)
endif()
add_test(NAME bench.ompl_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ompl_log.sh $<TARGET_FILE:planner_bench>
         ${OMPL_BENCHMARK_STATISTICS} ${CMAKE_CURRENT_BINARY_DIR}/ompl_log ${OMPL_LOG_PLANNERS})
set_tests_properties(bench.ompl_log PROPERTIES LABELS "bench" TIMEOUT 120)
