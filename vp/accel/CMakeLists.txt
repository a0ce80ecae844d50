# Types and the memory port shared by every accelerator block.
add_library(arborist_vp_accel_if INTERFACE)
target_include_directories(arborist_vp_accel_if INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_accel_if INTERFACE SystemC::systemc)
