# The configurable control layer: the register block, the query decoder, the phase machine
# and the variant policies that drive the execution substrate.
add_library(arborist_vp_control STATIC src/accel_reg_block.cpp src/query_decoder.cpp src/control_unit.cpp src/search_fmt.cpp src/search_arborist.cpp
            src/search_bfmt.cpp src/search_informed.cpp src/kd_host_build.cpp src/lookahead_fmt.cpp
            src/lookahead_arborist.cpp src/lookahead_exact.cpp)
target_include_directories(arborist_vp_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_control
  PUBLIC arborist_vp_common arborist_vp_kdtree arborist_vp_pqr arborist_vp_tree arborist_vp_multitree arborist_vp_collision arborist_vp_memory
         arborist_vp_lpe
         arborist_regmap arborist_workloads SystemC::systemc
  PRIVATE arborist_warnings)
