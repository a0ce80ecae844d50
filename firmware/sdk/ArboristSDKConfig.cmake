# The Arborist firmware SDK: find_package(ArboristSDK) in a project configured with
# -DCMAKE_TOOLCHAIN_FILE=<sdk>/share/arborist-sdk/toolchain.cmake and LANGUAGES C CXX ASM.
#
#   arborist_sdk_firmware(<target> [RUNTIME uart|semihost] [TRAP] [OPT <flags>...] [DIR <dir>])
#     makes the executable <target> a firmware image <target>.elf (see ArboristFirmware.cmake):
#     the SDK's flags, headers, _start, link.ld, the UART (default) or semihost runtime, the trap
#     library with TRAP; then <target>.map, <target>.dis and the image check.
#   ArboristSDK::options, ::start, ::runtime_uart, ::trap   the targets it uses
#   ARBORIST_SDK_PREFIX                                     <sdk>
# Cache: ARBORIST_SDK_OPT (optimisation flags, default -O2), ARBORIST_SDK_WERROR (OFF).
# The targets are built from the SDK's sources in the calling project: <sdk>/share/arborist-sdk/
# (common/start.S, common/link.ld, the UART runtime, hal/src/ the trap entry).
get_filename_component(ARBORIST_SDK_PREFIX "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
include("${CMAKE_CURRENT_LIST_DIR}/ArboristFirmware.cmake")

if(NOT CMAKE_CROSSCOMPILING OR NOT CMAKE_C_COMPILER MATCHES "riscv")
  set(ArboristSDK_FOUND FALSE)
  set(ArboristSDK_NOT_FOUND_MESSAGE
      "the firmware is cross-compiled: configure with "
      "-DCMAKE_TOOLCHAIN_FILE=${ARBORIST_SDK_PREFIX}/share/arborist-sdk/toolchain.cmake")
  return()
endif()
if(NOT CMAKE_ASM_COMPILER_LOADED OR NOT CMAKE_CXX_COMPILER_LOADED)
  set(ArboristSDK_FOUND FALSE)
  set(ArboristSDK_NOT_FOUND_MESSAGE "the SDK builds C++ and assembly sources: project(... LANGUAGES C CXX ASM)")
  return()
endif()

if(NOT TARGET arborist_sdk_options)
  # The multilib the arch flags select must be picolibc's rv32im/ilp32 (riscv32-picolibc.cmake).
  separate_arguments(_arborist_sdk_arch UNIX_COMMAND "${ARBORIST_RISCV_ARCH_FLAGS}")
  execute_process(COMMAND ${CMAKE_C_COMPILER} ${_arborist_sdk_arch} -print-multi-directory
                  RESULT_VARIABLE _arborist_sdk_rc OUTPUT_VARIABLE _arborist_sdk_multilib ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _arborist_sdk_rc EQUAL 0)
    set(ArboristSDK_FOUND FALSE)
    set(ArboristSDK_NOT_FOUND_MESSAGE "${CMAKE_C_COMPILER} has no picolibc.specs: install picolibc-riscv64-unknown-elf")
    return()
  elseif(NOT _arborist_sdk_multilib STREQUAL "rv32im/ilp32")
    message(WARNING "ArboristSDK: rv32imc/ilp32 selects the multilib '${_arborist_sdk_multilib}', "
                    "expected rv32im/ilp32")
  endif()

  set(ARBORIST_SDK_OPT "-O2" CACHE STRING "Optimisation flags of the firmware (an image's OPT overrides them)")
  option(ARBORIST_SDK_WERROR "Treat firmware warnings as errors" OFF)
  set(_arborist_sdk_werror "")
  if(ARBORIST_SDK_WERROR)
    set(_arborist_sdk_werror WERROR)
  endif()
  arborist_fw_targets(PREFIX arborist_sdk_ ROOT "${ARBORIST_SDK_PREFIX}/share/arborist-sdk"
                      PLATFORM_DEF "${ARBORIST_SDK_PREFIX}/include/arborist/regmap/platform.def"
                      INCLUDE_DIRS "${ARBORIST_SDK_PREFIX}/include" OPT "${ARBORIST_SDK_OPT}" ${_arborist_sdk_werror})
  foreach(_t options start runtime_uart trap)
    add_library(ArboristSDK::${_t} ALIAS arborist_sdk_${_t})
  endforeach()
endif()

function(arborist_sdk_firmware target)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "arborist_sdk_firmware(${target}): no such target (add_executable(${target} ...) first)")
  endif()
  arborist_fw_image(${target} PREFIX arborist_sdk_ ${ARGN})
endfunction()
