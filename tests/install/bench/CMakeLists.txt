# A test bench outside the tree, against the installed package (tests/install/install_bench.sh):
# the Commit Arbiter's TLM model and its RTL behind the one interface, on a seeded stream.
cmake_minimum_required(VERSION 3.22)
project(arborist_vp_bench LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(arborist_vp 0.1 REQUIRED)

add_executable(arbiter_bench arbiter_bench.cpp)
target_link_libraries(arbiter_bench PRIVATE arborist_vp::multitree arborist_vp::rtl)
# The RTL sources come with the package.
if(NOT EXISTS ${arborist_vp_RTL_DIR}/toolbox/commit_arbiter.sv)
  message(FATAL_ERROR "the package has no RTL sources in ${arborist_vp_RTL_DIR}")
endif()
