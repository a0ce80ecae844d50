# The Split Detector against the golden split rule (host/.../split_rule.hpp, header-only) and
# the Commit Arbiter against the golden claim order (the "vp" label comes from the folder).
# Every test case runs in its own process.
arborist_test(vp_split_detector_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/split_detector_test.cpp
              LIBS arborist_vp_multitree arborist_vp_memory arborist_vp_platform arborist_host LABELS unit TIMEOUT 60
              SC_MAIN)
arborist_test(vp_commit_arbiter_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/commit_arbiter_test.cpp
              LIBS arborist_vp_multitree arborist_vp_platform LABELS unit TIMEOUT 60 SC_MAIN)
