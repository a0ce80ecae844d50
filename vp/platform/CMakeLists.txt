# The platform's bus and peripherals: router, CLINT, UART, and the counter listing.
add_library(arborist_vp_platform STATIC
  src/router.cpp
  src/clint.cpp
  src/uart.cpp
)
target_include_directories(arborist_vp_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_platform PUBLIC arborist_vp_common arborist_vp_memory SystemC::systemc PRIVATE arborist_warnings)
