# The collision detector against the golden validators (the "vp" label comes from the folder).
arborist_test(vp_collision_detector_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision_detector_test.cpp
              LIBS arborist_vp_collision arborist_vp_memory arborist_vp_platform arborist_workloads
              LABELS unit TIMEOUT 60 SC_MAIN)
