# Parallel-Query Retrieval (docs/accel/pqr.md): the Neighbour Cache (ring buffer in its own
# MultiBankSram), the Balance FIFO, and the Query Identifier on the multi-bank Point Memory.
add_library(arborist_vp_pqr STATIC
  src/neighbour_cache.cpp
  src/balance_fifo.cpp
  src/query_identifier.cpp
  src/bounded_fifo.cpp
)
target_include_directories(arborist_vp_pqr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_pqr
  PUBLIC arborist_vp_common arborist_vp_memory arborist_vp_platform SystemC::systemc
  PRIVATE arborist_warnings)
