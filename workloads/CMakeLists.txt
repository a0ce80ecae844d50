# Maps, scenarios, samplers, edge-validity semantics and file formats, and the command-line
# flags that define a problem (shared by both front ends). Knows nothing of the planners or of
# SystemC.
add_library(arborist_workloads
  src/validator.cpp
  src/grid_map.cpp
  src/movingai.cpp
  src/generators.cpp
  src/sampling.cpp
  src/workload.cpp
  src/grid_workload.cpp
  src/voxel_map.cpp
  src/rtrbench.cpp
  src/octomap_loader.cpp
  src/arm.cpp
  src/voxel_workload.cpp
  src/arm_workload.cpp
  src/plan_svg.cpp
  src/command_line.cpp
  src/problem_flags.cpp
  src/result_schema.cpp
)
target_include_directories(arborist_workloads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_workloads PUBLIC Eigen3::Eigen Boost::program_options nlohmann_json::nlohmann_json
                      PRIVATE arborist_warnings ${OCTOMAP_LIBRARIES})
target_include_directories(arborist_workloads SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# `arborist-json`: reads the tools' results through the schema, for scripts and tests.
if(NOT ARBORIST_FUZZ)
  add_executable(arborist-json apps/arborist_json_main.cpp)
  target_link_libraries(arborist-json PRIVATE arborist_workloads arborist_warnings)
endif()
