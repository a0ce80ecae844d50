# The VP's ELF loader and GDB server (vp/loader, vp/debug): plain C++ tests, no SystemC.
# Labels "vp;unit": arborist_test passes one label through gtest_discover_tests intact, a list
# of two gets split into separate property arguments; so "unit" goes per test and "vp" to every
# test of this folder through the directory's LABELS property.
set_property(DIRECTORY APPEND PROPERTY LABELS vp)
arborist_test(elf_loader_test SOURCES elf_loader_test.cpp LIBS arborist_vp_loader LABELS unit TIMEOUT 60)

# Real toolchain output for the loader, built at build time when the RISC-V compiler exists.
# -Wl,-N keeps the ELF headers out of the first PT_LOAD; the plain -Ttext link puts them (and
# the segment start) one page below 0x80000000 (see the ToolchainDefaultLink test).
find_program(ARBORIST_RISCV_GCC riscv64-unknown-elf-gcc)
if(ARBORIST_RISCV_GCC)
  set(_probe_src ${CMAKE_CURRENT_SOURCE_DIR}/data/rv32_probe.c)
  set(_probe_flags -march=rv32imc -misa-spec=2.2 -mabi=ilp32 -O1 -ffreestanding -nostdlib -Ttext=0x80000000)
  set(_probe_n ${CMAKE_CURRENT_BINARY_DIR}/rv32_probe.elf)
  set(_probe_default ${CMAKE_CURRENT_BINARY_DIR}/rv32_probe_default.elf)
  add_custom_command(OUTPUT ${_probe_n}
    COMMAND ${ARBORIST_RISCV_GCC} ${_probe_flags} -Wl,-N -Wl,--no-warn-rwx-segments -o ${_probe_n} ${_probe_src}
    DEPENDS ${_probe_src} VERBATIM COMMENT "Building the RV32 probe ELF (-Wl,-N)")
  add_custom_command(OUTPUT ${_probe_default}
    COMMAND ${ARBORIST_RISCV_GCC} ${_probe_flags} -o ${_probe_default} ${_probe_src}
    DEPENDS ${_probe_src} VERBATIM COMMENT "Building the RV32 probe ELF (default link)")
  add_custom_target(elf_loader_test_inputs DEPENDS ${_probe_n} ${_probe_default})
  add_dependencies(elf_loader_test elf_loader_test_inputs)
  target_compile_definitions(elf_loader_test PRIVATE
    ARBORIST_TEST_RV32_ELF="${_probe_n}" ARBORIST_TEST_RV32_ELF_DEFAULT="${_probe_default}")
else()
  message(STATUS "riscv64-unknown-elf-gcc not found: the loader test skips the real-toolchain ELF")
endif()

arborist_test(gdb_server_test SOURCES gdb_server_test.cpp LIBS arborist_vp_debug Threads::Threads
              LABELS unit TIMEOUT 120)
find_program(ARBORIST_GDB_MULTIARCH gdb-multiarch)
if(ARBORIST_GDB_MULTIARCH)
  target_compile_definitions(gdb_server_test PRIVATE ARBORIST_GDB_MULTIARCH="${ARBORIST_GDB_MULTIARCH}")
else()
  message(STATUS "gdb-multiarch not found: the GDB server test skips the real-gdb session")
endif()
