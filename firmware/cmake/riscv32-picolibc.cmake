# CMake toolchain file: bare-metal RV32IMC / ilp32 with picolibc, using Debian 12's
# gcc-riscv64-unknown-elf (GCC 12) and picolibc-riscv64-unknown-elf (1.8).
#
#   cmake -S firmware -B build/fw -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/riscv32-picolibc.cmake
#
# -march=rv32imc -misa-spec=2.2: ISA spec 2.2 still counts Zicsr/Zifencei as part of I, so the
# assembler accepts csrr/csrw/fence.i, and GCC's multilib matching picks picolibc's
# rv32im/ilp32 libraries (rv32im code runs on an rv32imc core). Spelling the extensions out
# (rv32imc_zicsr_zifencei) would match no multilib and silently link the rv64 default
# libraries; the default 20191213 spec without them rejects every CSR instruction.
#
# There is no libstdc++ for the target: C++ is compiled with g++ but linked with the gcc
# driver (g++ would add -lstdc++), see CMAKE_CXX_LINK_EXECUTABLE below. The firmware uses no
# C++ library: no exceptions, RTTI, new/delete or thread-safe statics.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)

set(ARBORIST_RISCV_PREFIX "riscv64-unknown-elf-" CACHE STRING "Prefix of the bare-metal RISC-V GNU tools")
set(CMAKE_C_COMPILER ${ARBORIST_RISCV_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${ARBORIST_RISCV_PREFIX}g++)
set(CMAKE_ASM_COMPILER ${ARBORIST_RISCV_PREFIX}gcc)
find_program(CMAKE_OBJDUMP ${ARBORIST_RISCV_PREFIX}objdump)
find_program(CMAKE_OBJCOPY ${ARBORIST_RISCV_PREFIX}objcopy)
find_program(CMAKE_READELF ${ARBORIST_RISCV_PREFIX}readelf)
find_program(CMAKE_NM ${ARBORIST_RISCV_PREFIX}nm)
find_program(CMAKE_SIZE ${ARBORIST_RISCV_PREFIX}size)

# The compiler checks build a static library: a test executable would need our start files
# and linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Host flags from the environment mean nothing for this target (and -march=native or
# sanitizers would break it): ignore them.
set(ENV{CFLAGS} "")
set(ENV{CXXFLAGS} "")
set(ENV{ASMFLAGS} "")
set(ENV{LDFLAGS} "")

set(ARBORIST_RISCV_ARCH_FLAGS "-march=rv32imc -misa-spec=2.2 -mabi=ilp32 --specs=picolibc.specs")
set(CMAKE_C_FLAGS_INIT "${ARBORIST_RISCV_ARCH_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${ARBORIST_RISCV_ARCH_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ARBORIST_RISCV_ARCH_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "")

# Link C++ with the gcc driver (no -lstdc++); <FLAGS> carries the arch flags and the specs.
set(CMAKE_CXX_LINK_EXECUTABLE
    "<CMAKE_C_COMPILER> <FLAGS> <CMAKE_CXX_LINK_FLAGS> <LINK_FLAGS> <OBJECTS> -o <TARGET> <LINK_LIBRARIES>")

# Never pick up host libraries or headers.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
