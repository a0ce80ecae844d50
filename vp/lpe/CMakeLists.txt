# The Look-ahead Planning Engine (docs/accel/lpe.md): the reorder buffer of each Tree Unit. The
# control layer's scheduler (vp/control/src/lookahead_*.cpp) runs its stages.
add_library(arborist_vp_lpe STATIC src/reorder_buffer.cpp)
target_include_directories(arborist_vp_lpe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_lpe PUBLIC arborist_vp_common SystemC::systemc PRIVATE arborist_warnings)
