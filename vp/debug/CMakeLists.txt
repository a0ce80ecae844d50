# The GDB remote serial protocol server behind the VP's --gdb PORT. Plain C++17 and POSIX
# sockets, no SystemC: the core is reached through arborist::vp::DebugTarget.
add_library(arborist_vp_debug STATIC
  src/gdb_server.cpp
)
target_include_directories(arborist_vp_debug PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# serve() is meant to run on its own thread (shutdown() is called from another one).
target_link_libraries(arborist_vp_debug PUBLIC Threads::Threads PRIVATE arborist_warnings)
