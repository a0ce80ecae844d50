# The Arborist Toolbox: tree unit (heap and node state table), min-connect units, the
# collision detector, and the multi-tree blocks (Split Detector, Commit Arbiter). Each block
# keeps its sources in its own .cmake fragment.
include(${CMAKE_CURRENT_SOURCE_DIR}/collision.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/tree.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/multitree.cmake OPTIONAL)
