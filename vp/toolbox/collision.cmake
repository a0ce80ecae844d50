# The collision detector: eight (Config::units) Collision Detection Units reading the map
# memory through one MemPort, and the map image the VP loads for them (docs/accel/collision.md).
add_library(arborist_vp_collision STATIC
  ${CMAKE_CURRENT_LIST_DIR}/src/collision_detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/map_image.cpp
)
target_include_directories(arborist_vp_collision PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(arborist_vp_collision
  PUBLIC arborist_vp_common arborist_vp_memory arborist_vp_platform arborist_workloads arborist_regmap SystemC::systemc
  PRIVATE arborist_warnings)
