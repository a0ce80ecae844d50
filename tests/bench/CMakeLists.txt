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
