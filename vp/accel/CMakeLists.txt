# Types and the memory port shared by every accelerator block.
add_library(arborist_vp_accel_if INTERFACE)
target_include_directories(arborist_vp_accel_if INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_accel_if INTERFACE SystemC::systemc arborist_regmap)

# The accelerator top: register block, DMA, control unit, and the blocks joined together.
add_library(arborist_vp_accel STATIC src/accel_reg_block.cpp src/dma.cpp src/control_unit.cpp src/arborist_accel.cpp)
target_link_libraries(arborist_vp_accel
  PUBLIC arborist_vp_accel_if arborist_vp_kdtree arborist_vp_pqr arborist_vp_tree arborist_vp_collision arborist_vp_memory
         arborist_vp_platform arborist_regmap arborist_workloads SystemC::systemc
  PRIVATE arborist_warnings)
