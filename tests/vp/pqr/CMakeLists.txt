# Parallel-Query Retrieval: the Neighbour Cache, the Balance FIFO and the Query Identifier,
# each driven from a thread of its own test bench (pqr_bench.hpp). Every test case runs in
# its own process and builds its own hierarchy.
set_property(DIRECTORY PROPERTY LABELS vp)
arborist_test(vp_pqr_neighbour_cache_test SOURCES neighbour_cache_test.cpp
              LIBS arborist_vp_pqr LABELS unit SC_MAIN)
arborist_test(vp_pqr_balance_fifo_test SOURCES balance_fifo_test.cpp
              LIBS arborist_vp_pqr LABELS unit SC_MAIN)
arborist_test(vp_pqr_query_identifier_test SOURCES query_identifier_test.cpp
              LIBS arborist_vp_pqr LABELS unit SC_MAIN)
arborist_test(vp_pqr_point_memory_test SOURCES point_memory_test.cpp
              LIBS arborist_vp_pqr LABELS unit SC_MAIN)
arborist_test(vp_pqr_bounded_fifo_test SOURCES bounded_fifo_test.cpp
              LIBS arborist_vp_pqr LABELS unit)
# The list and valid-query storage from ample to one entry: the same result, cycles that never
# fall as it shrinks (the baseline, whose list FIFO bounds the lists, and PQR, whose ring does).
set(SWEEP ${CMAKE_CURRENT_SOURCE_DIR}/list_storage_sweep.sh)
set(SWEEP_OUT ${CMAKE_CURRENT_BINARY_DIR}/sweep)
add_test(NAME vp_pqr.list_storage_sweep.tigris
         COMMAND ${SWEEP} $<TARGET_FILE:arborist-vp> $<TARGET_FILE:arborist-json> ${SWEEP_OUT} 2d-maze 3000
                 asic-tigris 1048576:1048576 64:32 16:8 4:4 2:2 1:1)
add_test(NAME vp_pqr.list_storage_sweep.pqr
         COMMAND ${SWEEP} $<TARGET_FILE:arborist-vp> $<TARGET_FILE:arborist-json> ${SWEEP_OUT} 5d-arm 1500
                 asic-tigris+pqr 64:1048576 64:32 64:8 64:2 64:1)
set_tests_properties(vp_pqr.list_storage_sweep.tigris vp_pqr.list_storage_sweep.pqr PROPERTIES LABELS "vp;chip" TIMEOUT 900)
