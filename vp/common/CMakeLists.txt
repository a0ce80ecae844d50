# The ground floor every block may include: the memory port, the unit pool, the clock, the node
# and neighbour-entry formats, the limits and the counter list. It depends on nothing of ours.
add_library(arborist_vp_common STATIC src/counter_list.cpp)
target_include_directories(arborist_vp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_common PUBLIC arborist_regmap SystemC::systemc PRIVATE arborist_warnings)
