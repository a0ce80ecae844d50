# Maps, scenarios, samplers, edge-validity semantics and file formats, and the command-line
# flags that define a problem (shared by both front ends). Knows nothing of the planners or of
# SystemC.
# The version and the git commit of this build (arborist/workloads/build_info.hpp): one small
# generated .cpp, refreshed at every build and rewritten only when the commit changes.
set(ARBORIST_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(arborist_build_info_cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${ARBORIST_BUILD_INFO_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${ARBORIST_BUILD_INFO_CPP}
  COMMENT "" VERBATIM)
add_library(arborist_build_info STATIC ${ARBORIST_BUILD_INFO_CPP})
add_dependencies(arborist_build_info arborist_build_info_cpp)
target_include_directories(arborist_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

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
  src/provenance.cpp
)
target_include_directories(arborist_workloads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_workloads PUBLIC Eigen3::Eigen Boost::program_options nlohmann_json::nlohmann_json
                      arborist_build_info
                      PRIVATE arborist_warnings ${OCTOMAP_LIBRARIES})
target_include_directories(arborist_workloads SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})

# `arborist-json`: reads the tools' results through the schema, for scripts and tests.
if(NOT ARBORIST_FUZZ)
  add_executable(arborist-json apps/arborist_json_main.cpp)
  target_link_libraries(arborist-json PRIVATE arborist_workloads arborist_warnings)
endif()
