# The multi-bank SRAM model (system RAM and every memory inside the accelerator) and the
# Point Memory front (on-chip SRAM plus its spill region in system RAM).
add_library(arborist_vp_memory STATIC src/multibank_sram.cpp src/point_memory.cpp src/memory_front.cpp src/dma.cpp)
target_include_directories(arborist_vp_memory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_memory PUBLIC arborist_vp_common SystemC::systemc PRIVATE arborist_warnings)
