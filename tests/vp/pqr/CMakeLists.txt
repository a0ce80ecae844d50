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
