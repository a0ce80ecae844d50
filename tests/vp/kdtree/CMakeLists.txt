# The KD-tree subsystem: constructor against the golden KdTree, search against brute force.
# Every test case runs in its own process (SystemC cannot be reset) and builds its own bench.
set_property(DIRECTORY PROPERTY LABELS vp)
arborist_test(vp_kd_constructor_test SOURCES kd_constructor_test.cpp
              LIBS arborist_vp_kdtree arborist_host LABELS unit SC_MAIN)
arborist_test(vp_kd_search_test SOURCES kd_search_test.cpp
              LIBS arborist_vp_kdtree arborist_host LABELS unit SC_MAIN)
# The firmware's host-build KD-tree builder (header-only, freestanding), compiled for the host.
arborist_test(vp_kd_host_build_test SOURCES kd_host_build_test.cpp LIBS arborist_vp_kdtree LABELS unit SC_MAIN)
target_include_directories(vp_kd_host_build_test PRIVATE ${CMAKE_SOURCE_DIR}/firmware/hal/include)
arborist_test(vp_query_distributor_test SOURCES query_distributor_test.cpp
              LIBS arborist_vp_kdtree LABELS unit SC_MAIN)
arborist_test(vp_unit_pool_test SOURCES unit_pool_test.cpp LIBS arborist_vp_kdtree LABELS unit SC_MAIN)
