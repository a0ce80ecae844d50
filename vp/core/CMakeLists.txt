# The host core: an RV32IMC instruction-set simulator (M and U modes) as a plain C++ class.
# No SystemC here: the SystemC runner and the GDB runner drive the same class.
add_library(arborist_vp_core STATIC
  src/cycle_table.cpp
  src/rv32_decode.cpp
  src/rv32_core.cpp
  src/rv32_csr.cpp
  src/rv32_semihost.cpp
)
target_include_directories(arborist_vp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_vp_core PRIVATE arborist_warnings)
target_compile_features(arborist_vp_core PUBLIC cxx_std_17)
