# The Arborist Toolbox: tree unit (heap and node state table), min-connect units and the
# collision detector. Each block keeps its sources in its own .cmake fragment.
include(${CMAKE_CURRENT_SOURCE_DIR}/collision.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/tree.cmake OPTIONAL)
