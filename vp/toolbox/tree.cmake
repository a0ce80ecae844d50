# Tree unit (open-set heap with its spill level, node state table) and min-connect units.
add_library(arborist_vp_tree STATIC src/sram_heap.cpp src/tree_unit.cpp src/min_connect.cpp src/arborist_manager.cpp)
target_include_directories(arborist_vp_tree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_tree PUBLIC arborist_vp_common arborist_vp_memory arborist_vp_platform arborist_workloads SystemC::systemc
                      PRIVATE arborist_warnings)
