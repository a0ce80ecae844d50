# The platform's TLM blocks, driven by an expecting traffic generator through a protocol
# checker (support/). Every test case runs in its own process: each builds its own hierarchy.
# The "vp" label comes from the directory (arborist_test passes one label through
# gtest_discover_tests; a second one in LABELS would be dropped).
set_property(DIRECTORY PROPERTY LABELS vp)
add_library(arborist_vp_testbench STATIC
  support/traffic_generator.cpp
  support/protocol_checker.cpp
  support/recording_target.cpp
)
target_include_directories(arborist_vp_testbench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arborist_vp_testbench PUBLIC SystemC::systemc PRIVATE arborist_warnings)

arborist_test(vp_multibank_sram_test SOURCES multibank_sram_test.cpp
              LIBS arborist_vp_memory arborist_vp_platform arborist_vp_testbench LABELS unit SC_MAIN)
arborist_test(vp_mem_port_direct_test SOURCES mem_port_direct_test.cpp
              LIBS arborist_vp_memory arborist_vp_platform LABELS unit SC_MAIN)
arborist_test(vp_router_test SOURCES router_test.cpp
              LIBS arborist_vp_platform arborist_vp_memory arborist_vp_testbench LABELS unit SC_MAIN)
arborist_test(vp_clint_test SOURCES clint_test.cpp
              LIBS arborist_vp_platform arborist_vp_testbench LABELS unit SC_MAIN)
arborist_test(vp_uart_test SOURCES uart_test.cpp
              LIBS arborist_vp_platform arborist_vp_testbench LABELS unit SC_MAIN)
arborist_test(vp_testbench_test SOURCES testbench_test.cpp LIBS arborist_vp_testbench LABELS unit SC_MAIN)
