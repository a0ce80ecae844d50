# How a firmware image is built: the flags, the start-up and runtime objects, the linker script
# and the checks after linking. One file for the images of this repository (firmware/CMakeLists.txt)
# and for the installed SDK (lib/cmake/ArboristSDK/, a firmware developer's own project).
# Include it in a project cross-configured with riscv32-picolibc.cmake, languages C, CXX and ASM.
#
#   arborist_fw_targets(PREFIX <p> ROOT <dir> PLATFORM_DEF <file> INCLUDE_DIRS <dir>... [OPT <flags>] [WERROR])
#     ROOT holds common/ (start.S, link.ld, the UART runtime) and hal/src/ (the trap entry):
#     firmware/ here, share/arborist-sdk/ in the SDK. PLATFORM_DEF (vp/regmap/platform.def) gives
#     the RAM region the image check uses. OPT: optimisation flags of the runtime, the trap
#     library and, by default, the images (one string, e.g. "-O2"). Defines the targets
#       <p>options       INTERFACE: compile flags, include directories, -nostartfiles -T link.ld
#       <p>start         OBJECT: _start, tohost/fromhost (common/start.S)
#       <p>runtime_uart  OBJECT: stdout on the UART, _exit through tohost
#       <p>trap          STATIC: the trap entry and dispatcher (arborist::hal::trap::install)
#
#   arborist_fw_image(<target> PREFIX <p> [RUNTIME uart|semihost] [TRAP] [OPT <flags>...] [DIR <dir>])
#     Makes the executable <target> a firmware image: <DIR>/<target>.elf (DIR defaults to the
#     current binary directory) with _start, the runtime (uart: printf on the UART, exit through
#     tohost; semihost: picolibc's semihost library), the trap library with TRAP, and after
#     linking <target>.map, <target>.dis (objdump -d) and the image check (check_image.cmake).
include_guard(GLOBAL)

function(arborist_fw_targets)
  cmake_parse_arguments(A "WERROR" "PREFIX;ROOT;PLATFORM_DEF;OPT" "INCLUDE_DIRS" ${ARGN})
  foreach(arg PREFIX ROOT PLATFORM_DEF INCLUDE_DIRS)
    if(NOT A_${arg})
      message(FATAL_ERROR "arborist_fw_targets: ${arg} missing")
    endif()
  endforeach()
  if(NOT CMAKE_CROSSCOMPILING OR NOT CMAKE_ASM_COMPILER_LOADED)
    message(FATAL_ERROR "arborist_fw_targets: the firmware needs the RISC-V cross toolchain (configure with "
                        "-DCMAKE_TOOLCHAIN_FILE=.../riscv32-picolibc.cmake) and the languages C CXX ASM "
                        "(project(... LANGUAGES C CXX ASM))")
  endif()
  set(p ${A_PREFIX})

  # RAM from the platform map: the image check uses it, link.ld repeats it (regmap_test checks).
  file(READ "${A_PLATFORM_DEF}" platform_def)
  if(NOT platform_def MATCHES "ARBORIST_REGION\\(RAM, (0x[0-9A-Fa-f]+), (0x[0-9A-Fa-f]+)")
    message(FATAL_ERROR "${A_PLATFORM_DEF}: no RAM region")
  endif()
  set(link_script "${A_ROOT}/common/link.ld")
  separate_arguments(opt UNIX_COMMAND "${A_OPT}")
  set_property(GLOBAL PROPERTY ARBORIST_FW_${p}LINK_SCRIPT "${link_script}")
  set_property(GLOBAL PROPERTY ARBORIST_FW_${p}RAM_BASE "${CMAKE_MATCH_1}")
  set_property(GLOBAL PROPERTY ARBORIST_FW_${p}RAM_SIZE "${CMAKE_MATCH_2}")
  set_property(GLOBAL PROPERTY ARBORIST_FW_${p}OPT "${opt}")

  # Flags of every firmware object. -ffreestanding: no hosted assumptions about main or the
  # library; no C++ runtime pieces that need libstdc++/libsupc++ (exceptions, RTTI, guarded
  # statics); one section per function/object so --gc-sections (in picolibc.specs) drops the
  # unused ones; -g everywhere (the .elf keeps its symbols and DWARF for gdb).
  add_library(${p}options INTERFACE)
  target_compile_options(${p}options INTERFACE
    -g -ffreestanding -ffunction-sections -fdata-sections -fno-common
    -fno-asynchronous-unwind-tables -fno-unwind-tables
    -Wall -Wextra
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
    $<$<BOOL:${A_WERROR}>:-Werror>)
  target_include_directories(${p}options INTERFACE ${A_INCLUDE_DIRS})
  target_link_options(${p}options INTERFACE -nostartfiles "-T${link_script}")

  # _start (start.S) and tohost/fromhost: every image.
  add_library(${p}start OBJECT "${A_ROOT}/common/start.S")
  target_link_libraries(${p}start PRIVATE ${p}options)
  # The UART runtime: stdout on the UART, _exit through tohost. Object libraries, so that the
  # definitions libc needs (stdout, _exit) are always linked, whatever the archive order.
  add_library(${p}runtime_uart OBJECT "${A_ROOT}/common/uart_stdio.cpp" "${A_ROOT}/common/exit_tohost.cpp")
  target_link_libraries(${p}runtime_uart PRIVATE ${p}options)
  target_compile_options(${p}runtime_uart PRIVATE ${opt})
  # The trap entry and its C++ dispatcher, for the apps that install a handler.
  add_library(${p}trap STATIC "${A_ROOT}/hal/src/trap_entry.S" "${A_ROOT}/hal/src/trap.cpp")
  target_link_libraries(${p}trap PRIVATE ${p}options)
  target_compile_options(${p}trap PRIVATE ${opt})
  set_target_properties(${p}start ${p}runtime_uart ${p}trap PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF C_STANDARD 11)
endfunction()

function(arborist_fw_image name)
  cmake_parse_arguments(A "TRAP" "PREFIX;RUNTIME;DIR" "OPT" ${ARGN})
  set(p ${A_PREFIX})
  if(NOT TARGET ${p}options)
    message(FATAL_ERROR "arborist_fw_image(${name}): no targets of prefix '${p}' (arborist_fw_targets first)")
  endif()
  if(NOT A_RUNTIME)
    set(A_RUNTIME uart)
  endif()
  if(NOT A_OPT)
    get_property(A_OPT GLOBAL PROPERTY ARBORIST_FW_${p}OPT)
  endif()
  if(NOT A_DIR)
    set(A_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  get_property(link_script GLOBAL PROPERTY ARBORIST_FW_${p}LINK_SCRIPT)
  get_property(ram_base GLOBAL PROPERTY ARBORIST_FW_${p}RAM_BASE)
  get_property(ram_size GLOBAL PROPERTY ARBORIST_FW_${p}RAM_SIZE)

  target_sources(${name} PRIVATE $<TARGET_OBJECTS:${p}start>)
  target_link_libraries(${name} PRIVATE ${p}options)
  target_compile_options(${name} PRIVATE ${A_OPT})
  target_link_options(${name} PRIVATE ${A_OPT} "-Wl,-Map=${A_DIR}/${name}.map")
  if(A_RUNTIME STREQUAL "uart")
    target_sources(${name} PRIVATE $<TARGET_OBJECTS:${p}runtime_uart>)
  elseif(A_RUNTIME STREQUAL "semihost")
    target_link_options(${name} PRIVATE --oslib=semihost)
  else()
    message(FATAL_ERROR "arborist_fw_image(${name}): RUNTIME must be uart or semihost, not ${A_RUNTIME}")
  endif()
  if(A_TRAP)
    target_link_libraries(${name} PRIVATE ${p}trap)
  endif()
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    RUNTIME_OUTPUT_DIRECTORY "${A_DIR}"
    LINK_DEPENDS "${link_script}"
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF C_STANDARD 11)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DELF=$<TARGET_FILE:${name}> -DOUT=${A_DIR}/${name}.dis
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/disassemble.cmake
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} -DNM=${CMAKE_NM} -DRAM_BASE=${ram_base}
            -DRAM_SIZE=${ram_size} -DIMAGES=$<TARGET_FILE:${name}>
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/check_image.cmake
    BYPRODUCTS ${A_DIR}/${name}.dis ${A_DIR}/${name}.map
    COMMENT "firmware ${name}: ${name}.dis, image check"
    VERBATIM)
endfunction()
