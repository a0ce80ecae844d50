# The ArboristAccel platform firmware: freestanding C++17 for rv32imc/ilp32 with picolibc.
#
# Built from the host build through ExternalProject (firmware/ExternalFirmware.cmake), or on
# its own:
#   cmake -S firmware -B build/fw -G Ninja -DCMAKE_TOOLCHAIN_FILE=firmware/cmake/riscv32-picolibc.cmake
#   cmake --build build/fw
# Images: <build>/apps/<name>/<name>.elf (+ .dis, .map); the list is apps/apps.cmake.
cmake_minimum_required(VERSION 3.22)
project(arborist_firmware LANGUAGES C CXX ASM)

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/ is cross-compiled: configure it with "
                      "-DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/riscv32-picolibc.cmake")
endif()

set(ARBORIST_REGMAP_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../vp/regmap" CACHE PATH
    "vp/regmap: the register map (arborist_regs.def, platform.def, include/)")
get_filename_component(ARBORIST_REGMAP_DIR "${ARBORIST_REGMAP_DIR}" ABSOLUTE)
if(NOT EXISTS "${ARBORIST_REGMAP_DIR}/include/arborist/regmap/arborist_regs.hpp")
  message(FATAL_ERROR "ARBORIST_REGMAP_DIR=${ARBORIST_REGMAP_DIR} holds no include/arborist/regmap/arborist_regs.hpp")
endif()
set(ARBORIST_FW_OPT "-O2" CACHE STRING "Optimisation flags of the firmware images (an image's OPT overrides them)")
option(ARBORIST_FW_WERROR "Treat firmware warnings as errors" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)

# The flags, the start-up and runtime objects (fw_options, fw_start, fw_runtime_uart, fw_trap)
# and arborist_fw_image(): cmake/ArboristFirmware.cmake, which the SDK installs too.
include(cmake/ArboristFirmware.cmake)
set(_werror "")
if(ARBORIST_FW_WERROR)
  set(_werror WERROR)
endif()
arborist_fw_targets(PREFIX fw_ ROOT "${CMAKE_CURRENT_SOURCE_DIR}" PLATFORM_DEF "${ARBORIST_REGMAP_DIR}/platform.def"
                    INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/hal/include" "${ARBORIST_REGMAP_DIR}/include"
                    OPT "${ARBORIST_FW_OPT}" ${_werror})

set(ARBORIST_FIRMWARE_IMAGES "")
set(ARBORIST_FIRMWARE_NAMES "")

# arborist_firmware_image(NAME [RUNTIME uart|semihost] [TRAP] [OPT flags...] [EXIT code] [OUTPUT text]
#                         [SOURCES files...])   -- see apps/apps.cmake
function(arborist_firmware_image name)
  cmake_parse_arguments(A "TRAP" "RUNTIME;EXIT;OUTPUT" "OPT;SOURCES" ${ARGN})
  if(NOT A_SOURCES)
    set(A_SOURCES apps/${name}/main.cpp)
  endif()
  set(dir ${CMAKE_BINARY_DIR}/apps/${name})
  set(args PREFIX fw_ DIR ${dir})
  if(A_RUNTIME)
    list(APPEND args RUNTIME ${A_RUNTIME})
  endif()
  if(A_TRAP)
    list(APPEND args TRAP)
  endif()
  if(A_OPT)
    list(APPEND args OPT ${A_OPT})
  endif()
  add_executable(${name} ${A_SOURCES})
  arborist_fw_image(${name} ${args})
  set(ARBORIST_FIRMWARE_IMAGES ${ARBORIST_FIRMWARE_IMAGES} ${dir}/${name}.elf PARENT_SCOPE)
  set(ARBORIST_FIRMWARE_NAMES ${ARBORIST_FIRMWARE_NAMES} ${name} PARENT_SCOPE)
endfunction()

include(apps/apps.cmake)

# Sizes of every image after the build (text/data/bss per image).
add_custom_target(firmware_sizes ALL
  COMMAND ${CMAKE_SIZE} ${ARBORIST_FIRMWARE_IMAGES}
  VERBATIM)
add_dependencies(firmware_sizes ${ARBORIST_FIRMWARE_NAMES})
