# The KD-tree subsystem: the exactly balanced constructor, the search (Top-Tree Units, Bucket
# Units, top-tree and bucket caches) and the tree and index memories (docs/accel/kdtree.md).
add_library(arborist_vp_kdtree STATIC
  src/line_cache.cpp
  src/kd_constructor.cpp
  src/kd_search.cpp
  src/query_filter.cpp
  src/bucket_datapath.cpp
  src/query_distributor.cpp
  src/kd_subsystem.cpp
  src/batch_sampler.cpp
)
target_include_directories(arborist_vp_kdtree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_kdtree
  PUBLIC arborist_vp_common arborist_vp_memory arborist_vp_platform arborist_workloads SystemC::systemc
  PRIVATE arborist_warnings)
