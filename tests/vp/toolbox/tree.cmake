# The tree unit (open-set heap with its spill level, node state table), the min-connect units
# and the DMA engine, each driven from a thread of its own test bench (the "vp" label comes
# from the folder). Every test case runs in its own process and builds its own hierarchy.
arborist_test(vp_tree_unit_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/tree_unit_test.cpp
              LIBS arborist_vp_tree arborist_vp_memory arborist_vp_platform LABELS unit TIMEOUT 60 SC_MAIN)
arborist_test(vp_min_connect_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/min_connect_test.cpp
              LIBS arborist_vp_tree arborist_vp_memory arborist_vp_platform LABELS unit TIMEOUT 60 SC_MAIN)
arborist_test(vp_dma_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/dma_test.cpp
              LIBS arborist_vp_accel arborist_vp_memory arborist_vp_platform LABELS unit TIMEOUT 60 SC_MAIN)
# The Arborist Manager alone on hand-built tree states (a fake of its Tree Unit and Point
# Memory reads), against the golden Arborist's rules.
arborist_test(vp_arborist_manager_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/arborist_manager_test.cpp
              LIBS arborist_vp_tree arborist_vp_platform LABELS unit TIMEOUT 60 SC_MAIN)
