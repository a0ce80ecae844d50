# CMake toolchain file of the installed Arborist firmware SDK (<sdk>/share/arborist-sdk/):
#
#   cmake -S app -B build -DCMAKE_TOOLCHAIN_FILE=<sdk>/share/arborist-sdk/toolchain.cmake
#
# The cross compiler (riscv32-picolibc.cmake: riscv64-unknown-elf-gcc, picolibc, rv32imc/ilp32),
# and <sdk> as a search prefix, so that find_package(ArboristSDK) finds this SDK (cross builds
# search for packages under CMAKE_FIND_ROOT_PATH only).
include("${CMAKE_CURRENT_LIST_DIR}/riscv32-picolibc.cmake")
get_filename_component(_arborist_sdk_prefix "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
if(NOT _arborist_sdk_prefix IN_LIST CMAKE_FIND_ROOT_PATH)
  list(APPEND CMAKE_FIND_ROOT_PATH "${_arborist_sdk_prefix}")
endif()
if(NOT _arborist_sdk_prefix IN_LIST CMAKE_PREFIX_PATH)
  list(APPEND CMAKE_PREFIX_PATH "${_arborist_sdk_prefix}")
endif()
