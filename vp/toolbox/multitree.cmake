# The multi-tree blocks of the Arborist Manager: the Split Detector, reading Point Memory
# through one MemPort, and the Commit Arbiter (docs/accel/toolbox.md).
add_library(arborist_vp_multitree STATIC ${CMAKE_CURRENT_LIST_DIR}/src/split_detector.cpp
            ${CMAKE_CURRENT_LIST_DIR}/src/commit_arbiter.cpp)
target_include_directories(arborist_vp_multitree PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(arborist_vp_multitree PUBLIC arborist_vp_common SystemC::systemc
                      PRIVATE arborist_warnings)
