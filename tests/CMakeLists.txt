# The test suite. Each executable runs in its own process (gtest_discover_tests runs every
# test case as its own ctest entry).
find_package(GTest REQUIRED)
include(GoogleTest)

function(arborist_test name)
  cmake_parse_arguments(T "SC_MAIN" "TIMEOUT;ENV" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # SystemC programs start in sc_main (the test file defines it); the others use gtest's main.
  if(T_SC_MAIN)
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest arborist_warnings)
  else()
    # sc_main_stub: libsystemc's reference to sc_main, for tests that link SystemC without
    # running it (the asan preset's link refuses it unresolved).
    target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support/sc_main_stub.cpp)
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main arborist_warnings)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # One label per test here (gtest_discover_tests splits list-valued properties); a folder adds
  # its own with set_property(DIRECTORY PROPERTY LABELS ...).
  set(props TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
  if(T_ENV)
    list(APPEND props ENVIRONMENT "${T_ENV}")
  endif()
  gtest_discover_tests(${name} PROPERTIES ${props} DISCOVERY_TIMEOUT 60)
endfunction()

arborist_test(kdtree_test SOURCES unit/kdtree_test.cpp LIBS arborist_host LABELS unit)
arborist_test(workloads_2d_test SOURCES unit/workloads_2d_test.cpp LIBS arborist_workloads LABELS unit)
arborist_test(edge_resolution_test SOURCES unit/edge_resolution_test.cpp LIBS arborist_workloads LABELS unit)
arborist_test(result_schema_test SOURCES unit/result_schema_test.cpp LIBS arborist_workloads LABELS unit)
target_compile_definitions(result_schema_test PRIVATE ARBORIST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
arborist_test(discrete_checker_test SOURCES unit/discrete_checker_test.cpp LIBS arborist_workloads LABELS unit)
arborist_test(workloads_3d_arm_test SOURCES workloads_3d_arm_test.cpp LIBS arborist_workloads LABELS unit)
arborist_test(planner_properties_test SOURCES unit/planner_properties_test.cpp LIBS arborist_host LABELS planner)
arborist_test(bfmt_iafmt_test SOURCES bfmt_iafmt_test.cpp LIBS arborist_host LABELS planner)
arborist_test(systemc_smoke_test SOURCES unit/systemc_smoke_test.cpp LIBS SystemC::systemc LABELS unit SC_MAIN)

# The quality suite runs its cases in one process: the summary test reads their tallies.
add_executable(arborist_quality_test quality/arborist_quality_test.cpp)
target_include_directories(arborist_quality_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arborist_quality_test PRIVATE arborist_host GTest::gtest_main arborist_warnings)
add_test(NAME arborist_quality COMMAND arborist_quality_test)
set_tests_properties(arborist_quality PROPERTIES TIMEOUT 1200 LABELS quality)

# Tests on the real workload data, registered only where the data is.
if(EXISTS "${ARBORIST_WORKLOAD_DATA}/boston_city/Boston_0_1024.map")
  message(STATUS "real workload data: ${ARBORIST_WORKLOAD_DATA}")
  set(ARBORIST_DATA_ENV "ARBORIST_WORKLOAD_DATA=${ARBORIST_WORKLOAD_DATA}")
  arborist_test(real_data_3d_arm_test SOURCES real_data_3d_arm_test.cpp LIBS arborist_workloads LABELS real-data
                ENV "${ARBORIST_DATA_ENV}")
  arborist_test(real_data_2d_test SOURCES real/real_data_2d_test.cpp LIBS arborist_host LABELS real-data
                ENV "${ARBORIST_DATA_ENV}")
else()
  message(STATUS "real workload data not found at ${ARBORIST_WORKLOAD_DATA}: the real-data tests are not registered "
                 "(set -DARBORIST_WORKLOAD_DATA=DIR to point at it)")
endif()

# help_test(NAME "CMD..." "CODES" DEFAULT OPTION...): `CMD --help` lists exactly the options
# OPTION..., the default DEFAULT and the exit codes CODES, and the parser knows every option it
# lists (tests/cli/help.sh). The problem and planner flags are the ones both front ends take
# (workloads/include/arborist/workloads/problem_flags.hpp).
set(ARBORIST_PROBLEM_FLAGS map cfgs scenario map-seed seed samples samples-in samples-out radius start goal edge-check)
set(ARBORIST_PLANNER_FLAGS planner max-trees beta split histogram-bins parents no-termination-check no-heuristic
    iterations)
function(help_test name cmd codes default)
  add_test(NAME ${name} COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/help.sh "${cmd}" "${codes}" "${default}" ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

add_subdirectory(cli)
add_subdirectory(sdk)
add_subdirectory(install)
if(TARGET arborist-vp)
  add_subdirectory(corpus)
  add_subdirectory(determinism)
  add_subdirectory(sweep)
  add_subdirectory(explore)
  add_subdirectory(reproduce)
endif()
add_subdirectory(vp/platform)
add_subdirectory(vp/core)
add_subdirectory(vp/debug)
add_subdirectory(vp/soc)
add_subdirectory(vp/kdtree)
add_subdirectory(vp/pqr)
add_subdirectory(vp/toolbox)
add_subdirectory(vp/control)
add_subdirectory(vp/lpe)
add_subdirectory(vp/accel)
add_subdirectory(vp/energy)
add_subdirectory(rtl)
add_subdirectory(vp/longrun)
# OMPL (a test-only dependency) for the equivalence tests and the benchmark. Debian's
# omplConfig.cmake sets OMPL_INCLUDE_DIRS / OMPL_LIBRARIES without an imported target.
if(NOT TARGET arborist_ompl_iface)
  find_package(ompl QUIET)
  if(OMPL_FOUND)
    # Debian's config also lists the unversioned Boost .so files of the -dev packages, which
    # need not be installed; libompl.so pulls in its own dependencies, so keep what exists.
    set(_arborist_ompl_libs)
    foreach(_l IN LISTS OMPL_LIBRARIES)
      if(IS_ABSOLUTE "${_l}" AND EXISTS "${_l}")
        list(APPEND _arborist_ompl_libs "${_l}")
      endif()
    endforeach()
    add_library(arborist_ompl_iface INTERFACE)
    target_include_directories(arborist_ompl_iface SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(arborist_ompl_iface INTERFACE ${_arborist_ompl_libs})
  endif()
endif()

add_subdirectory(ompl)
add_subdirectory(bench)
