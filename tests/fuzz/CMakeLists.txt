# libFuzzer targets, one per parser or decoder (configured by the fuzz preset: ARBORIST_FUZZ=ON,
# clang++, every file built with -fsanitize=fuzzer-no-link,address,undefined). Each target's
# seed corpus is corpus/<name>/ (a few valid and a few broken inputs, and every input that ever
# broke the target). ctest runs every target briefly (label fuzz, ARBORIST_FUZZ_SECONDS each);
# scripts/fuzz runs them long.
set(ARBORIST_FUZZ_SECONDS 8 CACHE STRING "Seconds of each fuzz target's ctest run")

# The few sources of larger libraries that the targets need, without the rest of them.
add_library(fuzzlib_params STATIC ${CMAKE_SOURCE_DIR}/vp/common/src/params.cpp)
target_include_directories(fuzzlib_params PUBLIC ${CMAKE_SOURCE_DIR}/vp/common/include)
target_link_libraries(fuzzlib_params PUBLIC arborist_workloads PRIVATE arborist_warnings)

add_library(fuzzlib_query_decoder STATIC ${CMAKE_SOURCE_DIR}/vp/control/src/query_decoder.cpp)
target_include_directories(fuzzlib_query_decoder PUBLIC ${CMAKE_SOURCE_DIR}/vp/control/include
                                                     ${CMAKE_SOURCE_DIR}/vp/regmap/include)
target_link_libraries(fuzzlib_query_decoder PRIVATE arborist_warnings)

add_library(fuzzlib_accel_reg_block STATIC ${CMAKE_SOURCE_DIR}/vp/control/src/accel_reg_block.cpp)
target_link_libraries(fuzzlib_accel_reg_block PUBLIC fuzzlib_query_decoder SystemC::systemc PRIVATE arborist_warnings)

set(_runner ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh)
function(arborist_fuzz name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} arborist_workloads arborist_warnings)  # fuzz_support.hpp: InputError
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${name}
           COMMAND ${_runner} $<TARGET_FILE:fuzz_${name}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${ARBORIST_FUZZ_SECONDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

arborist_fuzz(movingai_map arborist_workloads)
arborist_fuzz(movingai_scen arborist_workloads)
arborist_fuzz(rtrbench_voxels arborist_workloads)
arborist_fuzz(octomap arborist_workloads)
arborist_fuzz(arm_map arborist_workloads)
arborist_fuzz(arm_cfgs arborist_workloads)
arborist_fuzz(samples arborist_workloads)
arborist_fuzz(params fuzzlib_params)
arborist_fuzz(elf arborist_vp_loader)
arborist_fuzz(iss arborist_vp_core)
target_include_directories(fuzz_iss PRIVATE ${CMAKE_SOURCE_DIR}/vp/core/src)  # the decoder's private header
arborist_fuzz(query_decoder fuzzlib_query_decoder)
arborist_fuzz(accel_regs fuzzlib_accel_reg_block)
arborist_fuzz(gdb_server arborist_vp_debug)

# fuzz_accel_query elaborates the whole accelerator: its libraries (vp/), the register map as an
# interface library (vp/regmap's own CMake also builds its tests and listing tool), and the
# accelerator's parameters (accel_params.cpp: the instance the target builds).
add_library(arborist_regmap INTERFACE)
target_include_directories(arborist_regmap INTERFACE ${CMAKE_SOURCE_DIR}/vp/regmap/include)
foreach(_d common memory platform kdtree pqr toolbox lpe control)
  add_subdirectory(${CMAKE_SOURCE_DIR}/vp/${_d} ${CMAKE_CURRENT_BINARY_DIR}/vp/${_d})
endforeach()
add_subdirectory(${CMAKE_SOURCE_DIR}/rtl ${CMAKE_CURRENT_BINARY_DIR}/rtl)  # the blocks' RTL models
add_subdirectory(${CMAKE_SOURCE_DIR}/vp/accel ${CMAKE_CURRENT_BINARY_DIR}/vp/accel)
add_library(fuzzlib_accel_params STATIC ${CMAKE_SOURCE_DIR}/vp/soc/src/accel_params.cpp)
target_include_directories(fuzzlib_accel_params PUBLIC ${CMAKE_SOURCE_DIR}/vp/soc/include)
target_link_libraries(fuzzlib_accel_params PUBLIC arborist_vp_accel PRIVATE arborist_warnings)
arborist_fuzz(accel_query fuzzlib_accel_params)
