cmake_minimum_required(VERSION 3.22)
project(arborist_vp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARBORIST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARBORIST_FUZZ "Build only the libFuzzer targets of tests/fuzz and the libraries they need (clang++)" OFF)
set(ARBORIST_WORKLOAD_DATA "${CMAKE_SOURCE_DIR}/../shared/workloads" CACHE PATH
    "Folder with the real workload data (Moving AI, RTRBench, OctoMap); optional")

# The project's own code: warnings on and clean. No FMA contraction anywhere: the golden
# planners and the virtual chip must round every operation the same way.
add_library(arborist_warnings INTERFACE)
target_compile_options(arborist_warnings INTERFACE -Wall -Wextra -ffp-contract=off)
if(ARBORIST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Boost: the headers, and Program_options for the front ends' command lines.
find_package(Boost REQUIRED COMPONENTS program_options)
# One JSON library for every result the tools write (workloads/.../result_schema.hpp).
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)
find_package(SystemCLanguage CONFIG REQUIRED)

enable_testing()

# The fuzz configuration (preset fuzz): the parsers' libraries and the fuzz targets only, every
# file instrumented for libFuzzer's coverage and built with ASan and UBSan.
if(ARBORIST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARBORIST_FUZZ needs clang++ (libFuzzer): configure with the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(workloads)
  add_subdirectory(vp/core)
  add_subdirectory(vp/loader)
  add_subdirectory(vp/debug)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(workloads)
add_subdirectory(host)
add_subdirectory(vp)
# The package for test benches outside the tree: `cmake --install <build> --component dev`.
include(cmake/ArboristPackage.cmake)
arborist_install_package(
  TARGETS arborist_warnings arborist_regmap arborist_build_info arborist_workloads arborist_host arborist_energy
          arborist_vp_common arborist_vp_memory arborist_vp_platform arborist_vp_core arborist_vp_loader
          arborist_vp_debug arborist_vp_kdtree arborist_vp_pqr arborist_vp_tree arborist_vp_collision
          arborist_vp_multitree arborist_vp_lpe arborist_vp_control arborist_vp_accel arborist_rtl arborist_vp_soc
  OWN_HEADERS arborist_regmap
  RTL_DIR ${PROJECT_SOURCE_DIR}/rtl)
# The firmware is cross-compiled for the RV32 host core by its own CMake project.
include(firmware/ExternalFirmware.cmake)
arborist_add_firmware()
# The firmware SDK: `cmake --install build/release --prefix P [--component sdk]`.
add_subdirectory(firmware/sdk)
# `arborist-vp run --workload` boots the plan image of this build unless --firmware says otherwise.
get_property(_arborist_fw_dir GLOBAL PROPERTY ARBORIST_FIRMWARE_DIR)
target_compile_definitions(arborist-vp PRIVATE ARBORIST_PLAN_FIRMWARE="${_arborist_fw_dir}/plan/plan.elf")
add_subdirectory(tests)
