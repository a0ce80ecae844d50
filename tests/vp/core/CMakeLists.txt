# The host core's instruction-set simulator: unit tests (hand-encoded programs on a trivial
# BusPort) and a benchmark program (not a test: it prints MIPS, asserts nothing).
# Labels "vp;unit": arborist_test passes a single label through gtest_discover_tests, so "vp"
# comes from the directory's LABELS property.
set_property(DIRECTORY APPEND PROPERTY LABELS vp)
arborist_test(rv32_core_test
  SOURCES
    rv32i_test.cpp
    rv32m_test.cpp
    rv32c_test.cpp
    rv32_priv_test.cpp
    rv32_system_test.cpp
    rv32_debug_test.cpp
  LIBS arborist_vp_core
  LABELS unit)

add_executable(rv32_core_bench rv32_core_bench.cpp)
target_include_directories(rv32_core_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rv32_core_bench PRIVATE arborist_vp_core arborist_warnings)
