set_property(DIRECTORY PROPERTY LABELS vp)
include(${CMAKE_CURRENT_SOURCE_DIR}/collision.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/tree.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/multitree.cmake OPTIONAL)
