# Builds the firmware (firmware/, cross-compiled for rv32imc with picolibc) from the host
# build as an ExternalProject, and tells the host build where the images are.
#
# Top level:
#   include(firmware/ExternalFirmware.cmake)
#   arborist_add_firmware()            # after enable_testing(), so its image check registers
#
# Options of arborist_add_firmware (all optional):
#   NAME <target>        the ExternalProject target (default: firmware)
#   BINARY_DIR <dir>     the firmware build tree (default: ${CMAKE_BINARY_DIR}/firmware)
#   REGMAP_DIR <dir>     the register map (default: vp/regmap next to firmware/)
#   OPT <flags>          optimisation flags of the images (default: the firmware's -O2)
#
# Afterwards, in the calling scope and as GLOBAL properties of the same names (so any
# directory, whatever the add_subdirectory order, can get_property(... GLOBAL PROPERTY ...)):
#   ARBORIST_FIRMWARE_TARGET           the ExternalProject target: add_dependencies(x firmware)
#   ARBORIST_FIRMWARE_DIR              <binary dir>/apps
#   ARBORIST_FIRMWARE_NAMES            hello;fail;timer_irq;...
#   ARBORIST_FIRMWARE_IMAGES           the .elf paths, same order
#   ARBORIST_FIRMWARE_<name>_ELF       <binary dir>/apps/<name>/<name>.elf
#   ARBORIST_FIRMWARE_<name>_DIS       <binary dir>/apps/<name>/<name>.dis
#   ARBORIST_FIRMWARE_<name>_RUNTIME   uart | semihost
#   ARBORIST_FIRMWARE_<name>_EXIT      the exit code a correct run gives, or "trap"
#   ARBORIST_FIRMWARE_<name>_OUTPUT    a line its console must show
# and the same as set() lines in ${CMAKE_BINARY_DIR}/arborist_firmware_images.cmake.
# The test firmware_images (label unit) re-checks every image's ELF header, entry point,
# tohost and sections. The images are build byproducts of the firmware target (BUILD_ALWAYS:
# every host build runs the firmware's own incremental build).
#
# Without the cross toolchain the configure fails with the Debian packages to install;
# -DARBORIST_BUILD_FIRMWARE=OFF skips the firmware (ARBORIST_FIRMWARE_NAMES is then empty).
include_guard(GLOBAL)
include(ExternalProject)

set(_ARBORIST_FIRMWARE_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}")
option(ARBORIST_BUILD_FIRMWARE
       "Cross-compile the rv32 firmware images (gcc-riscv64-unknown-elf, picolibc-riscv64-unknown-elf)" ON)

function(arborist_add_firmware)
  cmake_parse_arguments(FW "" "NAME;BINARY_DIR;REGMAP_DIR;OPT" "" ${ARGN})
  if(NOT FW_NAME)
    set(FW_NAME firmware)
  endif()
  if(NOT FW_BINARY_DIR)
    set(FW_BINARY_DIR "${CMAKE_BINARY_DIR}/firmware")
  endif()
  if(NOT FW_REGMAP_DIR)
    set(FW_REGMAP_DIR "${_ARBORIST_FIRMWARE_SOURCE_DIR}/../vp/regmap")
  endif()
  get_filename_component(FW_REGMAP_DIR "${FW_REGMAP_DIR}" ABSOLUTE)
  set(toolchain "${_ARBORIST_FIRMWARE_SOURCE_DIR}/cmake/riscv32-picolibc.cmake")

  set(ARBORIST_FIRMWARE_NAMES "")
  set(ARBORIST_FIRMWARE_IMAGES "")
  if(NOT ARBORIST_BUILD_FIRMWARE)
    message(STATUS "firmware: not built (ARBORIST_BUILD_FIRMWARE=OFF)")
    set(ARBORIST_FIRMWARE_NAMES "" PARENT_SCOPE)
    set(ARBORIST_FIRMWARE_IMAGES "" PARENT_SCOPE)
    set_property(GLOBAL PROPERTY ARBORIST_FIRMWARE_NAMES "")
    set_property(GLOBAL PROPERTY ARBORIST_FIRMWARE_IMAGES "")
    return()
  endif()

  # The cross toolchain and picolibc, checked here so that a missing package is one clear
  # message at configure time rather than a failure inside the sub-build.
  find_program(ARBORIST_RISCV_GCC riscv64-unknown-elf-gcc)
  find_program(ARBORIST_RISCV_READELF riscv64-unknown-elf-readelf)
  find_program(ARBORIST_RISCV_NM riscv64-unknown-elf-nm)
  set(missing "")
  if(NOT ARBORIST_RISCV_GCC OR NOT ARBORIST_RISCV_READELF OR NOT ARBORIST_RISCV_NM)
    set(missing "gcc-riscv64-unknown-elf (riscv64-unknown-elf-gcc, binutils)")
  else()
    execute_process(
      COMMAND ${ARBORIST_RISCV_GCC} -march=rv32imc -misa-spec=2.2 -mabi=ilp32 --specs=picolibc.specs -print-multi-directory
      RESULT_VARIABLE rc OUTPUT_VARIABLE multilib ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0)
      set(missing "picolibc-riscv64-unknown-elf (picolibc.specs: ${err})")
    elseif(NOT multilib STREQUAL "rv32im/ilp32")
      message(WARNING "firmware: rv32imc/ilp32 selects the multilib '${multilib}', expected rv32im/ilp32")
    endif()
  endif()
  if(missing)
    message(FATAL_ERROR "firmware: the RISC-V cross toolchain is missing: install ${missing} "
                        "(Debian: apt-get install gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf), "
                        "or configure with -DARBORIST_BUILD_FIRMWARE=OFF")
  endif()

  # The image list: apps/apps.cmake, read with a recording arborist_firmware_image().
  macro(arborist_firmware_image _name)
    cmake_parse_arguments(_IMG "TRAP" "RUNTIME;EXIT;OUTPUT" "OPT;SOURCES" ${ARGN})
    if(NOT _IMG_RUNTIME)
      set(_IMG_RUNTIME uart)
    endif()
    list(APPEND ARBORIST_FIRMWARE_NAMES ${_name})
    list(APPEND ARBORIST_FIRMWARE_IMAGES "${FW_BINARY_DIR}/apps/${_name}/${_name}.elf")
    set(ARBORIST_FIRMWARE_${_name}_ELF "${FW_BINARY_DIR}/apps/${_name}/${_name}.elf")
    set(ARBORIST_FIRMWARE_${_name}_DIS "${FW_BINARY_DIR}/apps/${_name}/${_name}.dis")
    set(ARBORIST_FIRMWARE_${_name}_RUNTIME "${_IMG_RUNTIME}")
    set(ARBORIST_FIRMWARE_${_name}_EXIT "${_IMG_EXIT}")
    set(ARBORIST_FIRMWARE_${_name}_OUTPUT "${_IMG_OUTPUT}")
  endmacro()
  include("${_ARBORIST_FIRMWARE_SOURCE_DIR}/apps/apps.cmake")

  set(byproducts "")
  foreach(name IN LISTS ARBORIST_FIRMWARE_NAMES)
    list(APPEND byproducts ${ARBORIST_FIRMWARE_${name}_ELF} ${ARBORIST_FIRMWARE_${name}_DIS})
  endforeach()

  set(cmake_args
    "-DCMAKE_TOOLCHAIN_FILE=${toolchain}"
    "-DARBORIST_REGMAP_DIR=${FW_REGMAP_DIR}")
  if(FW_OPT)
    list(APPEND cmake_args "-DARBORIST_FW_OPT=${FW_OPT}")
  endif()
  ExternalProject_Add(${FW_NAME}
    SOURCE_DIR "${_ARBORIST_FIRMWARE_SOURCE_DIR}"
    BINARY_DIR "${FW_BINARY_DIR}"
    PREFIX "${FW_BINARY_DIR}-ep"
    CMAKE_ARGS ${cmake_args}
    BUILD_ALWAYS ON
    CONFIGURE_HANDLED_BY_BUILD ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${byproducts})

  # The images re-checked as a test (the sub-build checks each one after linking, too).
  file(READ "${FW_REGMAP_DIR}/platform.def" platform_def)
  if(NOT platform_def MATCHES "ARBORIST_REGION\\(RAM, (0x[0-9A-Fa-f]+), (0x[0-9A-Fa-f]+)")
    message(FATAL_ERROR "${FW_REGMAP_DIR}/platform.def: no RAM region")
  endif()
  add_test(NAME firmware_images
    COMMAND ${CMAKE_COMMAND} -DREADELF=${ARBORIST_RISCV_READELF} -DNM=${ARBORIST_RISCV_NM}
            -DRAM_BASE=${CMAKE_MATCH_1} -DRAM_SIZE=${CMAKE_MATCH_2} "-DIMAGES=${ARBORIST_FIRMWARE_IMAGES}"
            -P "${_ARBORIST_FIRMWARE_SOURCE_DIR}/cmake/check_image.cmake")
  set_tests_properties(firmware_images PROPERTIES LABELS unit TIMEOUT 60)

  # Export: calling scope, GLOBAL properties, and a file.
  set(lines "# Generated by arborist_add_firmware() (firmware/ExternalFirmware.cmake)\n")
  foreach(var ARBORIST_FIRMWARE_TARGET ARBORIST_FIRMWARE_DIR ARBORIST_FIRMWARE_NAMES ARBORIST_FIRMWARE_IMAGES)
    if(var STREQUAL "ARBORIST_FIRMWARE_TARGET")
      set(value "${FW_NAME}")
    elseif(var STREQUAL "ARBORIST_FIRMWARE_DIR")
      set(value "${FW_BINARY_DIR}/apps")
    else()
      set(value "${${var}}")
    endif()
    set(${var} "${value}" PARENT_SCOPE)
    set_property(GLOBAL PROPERTY ${var} "${value}")
    string(APPEND lines "set(${var} \"${value}\")\n")
  endforeach()
  foreach(name IN LISTS ARBORIST_FIRMWARE_NAMES)
    foreach(what ELF DIS RUNTIME EXIT OUTPUT)
      set(var ARBORIST_FIRMWARE_${name}_${what})
      set(${var} "${${var}}" PARENT_SCOPE)
      set_property(GLOBAL PROPERTY ${var} "${${var}}")
      string(APPEND lines "set(${var} \"${${var}}\")\n")
    endforeach()
  endforeach()
  file(WRITE "${CMAKE_BINARY_DIR}/arborist_firmware_images.cmake" "${lines}")
  list(LENGTH ARBORIST_FIRMWARE_NAMES count)
  message(STATUS "firmware: ${count} images in ${FW_BINARY_DIR}/apps (target ${FW_NAME})")
endfunction()
