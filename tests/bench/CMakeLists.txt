# planner_bench: times the golden planners side by side with OMPL's FMT* (a plain program,
# not a test). Without OMPL it builds and runs the OMPL rows as "not available".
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

add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE arborist_host arborist_warnings)
if(TARGET arborist_ompl_iface)
  # The OMPL bridge is shared with the equivalence tests.
  target_include_directories(planner_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ompl)
  target_link_libraries(planner_bench PRIVATE arborist_ompl_iface)
  target_compile_definitions(planner_bench PRIVATE ARBORIST_BENCH_OMPL=1)
endif()
