# The ArboristAccel top: it instantiates every block and memory and binds their sockets.
add_library(arborist_vp_accel STATIC src/arborist_accel.cpp)
target_include_directories(arborist_vp_accel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_accel
  PUBLIC arborist_vp_control arborist_vp_common arborist_vp_kdtree arborist_vp_pqr arborist_vp_tree arborist_vp_collision
         arborist_vp_memory arborist_vp_platform arborist_regmap arborist_workloads SystemC::systemc
  PRIVATE arborist_rtl arborist_warnings)
