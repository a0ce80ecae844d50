# The ground floor every block may include: the memory port, the unit pool, the clock, the node
# and neighbour-entry formats, the limits, the counter list, the timeline and the parameter set (each block
# declares and reads its own parameters through it). It depends on no other vp library; its
# errors are arborist::InputError (workloads/error.hpp).
add_library(arborist_vp_common STATIC src/counter_list.cpp src/params.cpp src/timeline.cpp)
target_include_directories(arborist_vp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_common PUBLIC arborist_regmap arborist_workloads SystemC::systemc
                      PRIVATE arborist_warnings)
