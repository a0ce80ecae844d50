# Equivalence of our FMT* with OMPL's ompl::geometric::FMT (Debian: libompl-dev 1.5).
# OMPL ships a plain config file (omplConfig.cmake: OMPL_INCLUDE_DIRS, OMPL_LIBRARIES, no
# imported target): tests/CMakeLists.txt wraps it in arborist_ompl_iface. Without OMPL these tests are left out.
if(NOT TARGET arborist_ompl_iface)
  message(STATUS "OMPL not found: the OMPL equivalence tests are not built")
  return()
endif()
message(STATUS "OMPL ${OMPL_VERSION}: building the OMPL equivalence tests")

if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

foreach(t ompl_fmt_equivalence_test ompl_fmt_real_data_test)
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE arborist_host arborist_ompl_iface GTest::gtest_main arborist_warnings)
endforeach()

gtest_discover_tests(ompl_fmt_equivalence_test PROPERTIES TIMEOUT 300 LABELS ompl DISCOVERY_TIMEOUT 60)

# `arborist plan --samples-in FILE --precision float64` (the front end as a user runs it) against
# OMPL on a sample file of full-precision doubles.
add_executable(ompl_fmt_sample_file_test ompl_fmt_sample_file_test.cpp)
target_include_directories(ompl_fmt_sample_file_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_fmt_sample_file_test PRIVATE arborist_host arborist_ompl_iface GTest::gtest_main
                      arborist_warnings)
target_compile_definitions(ompl_fmt_sample_file_test PRIVATE ARBORIST_CLI="$<TARGET_FILE:arborist>")
add_dependencies(ompl_fmt_sample_file_test arborist)
gtest_discover_tests(ompl_fmt_sample_file_test PROPERTIES TIMEOUT 300 LABELS ompl DISCOVERY_TIMEOUT 60)

# The real Moving AI maps: only when the data folder exists. The test reads the folder from
# the environment (and skips if a map is missing). Labels ompl and real-data: a list value does
# not survive gtest_discover_tests's PROPERTIES, so a ctest include file run after the
# discovered tests sets them.
if(DEFINED ARBORIST_WORKLOAD_DATA AND EXISTS "${ARBORIST_WORKLOAD_DATA}")
  get_filename_component(_arborist_data "${ARBORIST_WORKLOAD_DATA}" ABSOLUTE)
  gtest_discover_tests(ompl_fmt_real_data_test TEST_LIST ompl_fmt_real_data_tests
    PROPERTIES TIMEOUT 300 ENVIRONMENT "ARBORIST_WORKLOAD_DATA=${_arborist_data}"
    DISCOVERY_TIMEOUT 60)
  set(_labels_file "${CMAKE_CURRENT_BINARY_DIR}/ompl_fmt_real_data_labels.cmake")
  file(WRITE "${_labels_file}"
       "if(ompl_fmt_real_data_tests)\n  set_tests_properties(\${ompl_fmt_real_data_tests} PROPERTIES LABELS \"ompl;real-data\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_file}")
endif()
