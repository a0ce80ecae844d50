# The ELF loader: parses ELF32 little-endian RISC-V executables (bounds-checked) and places their
# PT_LOAD segments into the chip's memories. Plain C++17, no SystemC.
add_library(arborist_vp_loader STATIC
  src/elf_loader.cpp
)
target_include_directories(arborist_vp_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# arborist::InputError (workloads/include/arborist/workloads/error.hpp) is what the loader throws.
target_link_libraries(arborist_vp_loader PUBLIC arborist_workloads PRIVATE arborist_warnings)
