# The golden planners of the FMT* family and the `arborist` front end. Knows nothing of SystemC.
add_library(arborist_host
  src/kdtree.cpp
  src/roadmap.cpp
  src/worker_pool.cpp
  src/fmt.cpp
  src/arborist.cpp
  src/bfmt.cpp
  src/iafmt.cpp
  src/planners.cpp
  src/result_json.cpp
  src/output_file.cpp
)
target_include_directories(arborist_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_host PUBLIC arborist_workloads Threads::Threads PRIVATE arborist_warnings)

add_executable(arborist apps/arborist_main.cpp)
target_link_libraries(arborist PRIVATE arborist_host arborist_warnings)
