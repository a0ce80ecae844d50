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

# RAM from the platform map: the image check uses it, link.ld repeats it (regmap_test checks).
file(READ "${ARBORIST_REGMAP_DIR}/platform.def" _platform_def)
if(NOT _platform_def MATCHES "ARBORIST_REGION\\(RAM, (0x[0-9A-Fa-f]+), (0x[0-9A-Fa-f]+)")
  message(FATAL_ERROR "${ARBORIST_REGMAP_DIR}/platform.def: no RAM region")
endif()
set(ARBORIST_FW_RAM_BASE ${CMAKE_MATCH_1})
set(ARBORIST_FW_RAM_SIZE ${CMAKE_MATCH_2})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)

set(FW_LINK_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/common/link.ld")

# Flags of every firmware object. -ffreestanding: no hosted assumptions about main or the
# library; no C++ runtime pieces that need libstdc++/libsupc++ (exceptions, RTTI, guarded
# statics); one section per function/object so --gc-sections (in picolibc.specs) drops the
# unused ones; -g everywhere (the .elf keeps its symbols and DWARF for gdb).
add_library(fw_options INTERFACE)
target_compile_options(fw_options INTERFACE
  -g -ffreestanding -ffunction-sections -fdata-sections -fno-common
  -fno-asynchronous-unwind-tables -fno-unwind-tables
  -Wall -Wextra
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
  $<$<BOOL:${ARBORIST_FW_WERROR}>:-Werror>)
target_include_directories(fw_options INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/hal/include
  ${ARBORIST_REGMAP_DIR}/include)
target_link_options(fw_options INTERFACE -nostartfiles "-T${FW_LINK_SCRIPT}")

separate_arguments(FW_OPT_FLAGS UNIX_COMMAND "${ARBORIST_FW_OPT}")

# _start (start.S) and tohost/fromhost: every image.
add_library(fw_start OBJECT common/start.S)
target_link_libraries(fw_start PRIVATE fw_options)
# The UART runtime: stdout on the UART, _exit through tohost. Object libraries, so that the
# definitions libc needs (stdout, _exit) are always linked, whatever the archive order.
add_library(fw_runtime_uart OBJECT common/uart_stdio.cpp common/exit_tohost.cpp)
target_link_libraries(fw_runtime_uart PRIVATE fw_options)
target_compile_options(fw_runtime_uart PRIVATE ${FW_OPT_FLAGS})
# The trap entry and its C++ dispatcher, for the apps that install a handler.
add_library(fw_trap STATIC hal/src/trap_entry.S hal/src/trap.cpp)
target_link_libraries(fw_trap PRIVATE fw_options)
target_compile_options(fw_trap PRIVATE ${FW_OPT_FLAGS})

set(ARBORIST_FIRMWARE_IMAGES "")
set(ARBORIST_FIRMWARE_NAMES "")

# arborist_firmware_image(NAME [RUNTIME uart|semihost] [TRAP] [OPT flags...] [EXIT code] [OUTPUT text]
#                         [SOURCES files...])   -- see apps/apps.cmake
function(arborist_firmware_image name)
  cmake_parse_arguments(A "TRAP" "RUNTIME;EXIT;OUTPUT" "OPT;SOURCES" ${ARGN})
  if(NOT A_SOURCES)
    set(A_SOURCES apps/${name}/main.cpp)
  endif()
  if(NOT A_RUNTIME)
    set(A_RUNTIME uart)
  endif()
  if(NOT A_OPT)
    set(A_OPT ${FW_OPT_FLAGS})
  endif()
  set(dir ${CMAKE_BINARY_DIR}/apps/${name})

  add_executable(${name} ${A_SOURCES} $<TARGET_OBJECTS:fw_start>)
  target_link_libraries(${name} PRIVATE fw_options)
  target_compile_options(${name} PRIVATE ${A_OPT})
  target_link_options(${name} PRIVATE ${A_OPT} "-Wl,-Map=${dir}/${name}.map")
  if(A_RUNTIME STREQUAL "uart")
    target_sources(${name} PRIVATE $<TARGET_OBJECTS:fw_runtime_uart>)
  elseif(A_RUNTIME STREQUAL "semihost")
    target_link_options(${name} PRIVATE --oslib=semihost)
  else()
    message(FATAL_ERROR "arborist_firmware_image(${name}): RUNTIME must be uart or semihost, not ${A_RUNTIME}")
  endif()
  if(A_TRAP)
    target_link_libraries(${name} PRIVATE fw_trap)
  endif()
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    RUNTIME_OUTPUT_DIRECTORY ${dir}
    LINK_DEPENDS ${FW_LINK_SCRIPT})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DELF=$<TARGET_FILE:${name}> -DOUT=${dir}/${name}.dis
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/disassemble.cmake
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DNM=${CMAKE_NM} -DRAM_BASE=${ARBORIST_FW_RAM_BASE}
            -DRAM_SIZE=${ARBORIST_FW_RAM_SIZE} -DIMAGES=$<TARGET_FILE:${name}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_image.cmake
    BYPRODUCTS ${dir}/${name}.dis ${dir}/${name}.map
    COMMENT "firmware ${name}: ${name}.dis, image check"
    VERBATIM)
  set(ARBORIST_FIRMWARE_IMAGES ${ARBORIST_FIRMWARE_IMAGES} ${dir}/${name}.elf PARENT_SCOPE)
  set(ARBORIST_FIRMWARE_NAMES ${ARBORIST_FIRMWARE_NAMES} ${name} PARENT_SCOPE)
endfunction()

include(apps/apps.cmake)

# Sizes of every image after the build (text/data/bss per image).
add_custom_target(firmware_sizes ALL
  COMMAND ${CMAKE_SIZE} ${ARBORIST_FIRMWARE_IMAGES}
  VERBATIM)
add_dependencies(firmware_sizes ${ARBORIST_FIRMWARE_NAMES})
