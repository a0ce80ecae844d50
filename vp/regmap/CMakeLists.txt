# The ArboristAccel register map: one source (arborist_regs.def, platform.def), expanded by
# the headers in include/ for the VP (host) and the firmware (cross, through
# -DARBORIST_REGMAP_DIR). The firmware build includes only include/ and the .def files.
add_library(arborist_regmap INTERFACE)
target_include_directories(arborist_regmap INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(arborist_regmap INTERFACE cxx_std_17)
add_library(arborist::regmap ALIAS arborist_regmap)

# Warnings: the project's target when the top level defines it, else the same flags.
if(TARGET arborist_warnings)
  set(_regmap_warnings arborist_warnings)
else()
  add_library(arborist_regmap_warnings INTERFACE)
  target_compile_options(arborist_regmap_warnings INTERFACE -Wall -Wextra)
  set(_regmap_warnings arborist_regmap_warnings)
endif()

# The listing / Markdown renderer (vp/regmap/README.md's generated section).
add_executable(arborist_regmap_doc tools/regmap_doc.cpp)
target_link_libraries(arborist_regmap_doc PRIVATE arborist_regmap ${_regmap_warnings})

find_package(GTest QUIET)
if(GTest_FOUND)
  include(GoogleTest)
  if(COMMAND arborist_test)
    arborist_test(regmap_test SOURCES test/regmap_test.cpp LIBS arborist_regmap LABELS unit)
  else()
    add_executable(regmap_test test/regmap_test.cpp)
    target_link_libraries(regmap_test PRIVATE arborist_regmap GTest::gtest_main ${_regmap_warnings})
    add_test(NAME regmap_test COMMAND regmap_test)
    set_tests_properties(regmap_test PROPERTIES LABELS unit)
  endif()
  target_compile_definitions(regmap_test PRIVATE ARBORIST_REGMAP_README="${CMAKE_CURRENT_SOURCE_DIR}/README.md")
  set(_fw_link_ld ${CMAKE_CURRENT_SOURCE_DIR}/../../firmware/common/link.ld)
  if(EXISTS ${_fw_link_ld})
    get_filename_component(_fw_link_ld ${_fw_link_ld} ABSOLUTE)
    target_compile_definitions(regmap_test PRIVATE ARBORIST_FIRMWARE_LINK_LD="${_fw_link_ld}")
  endif()
else()
  message(STATUS "GTest not found: regmap_test is not built")
endif()

# The firmware SDK (component sdk, see firmware/sdk/): the headers and the .def files, side by
# side in include/arborist/regmap/. The headers here reach the .def files as "../../../x.def";
# the installed copies name them "x.def" (the including file's own directory), so the installed
# tree is self-contained.
include(GNUInstallDirs)
set(_regmap_sdk_dir ${CMAKE_CURRENT_BINARY_DIR}/sdk-include/arborist/regmap)
file(GLOB _regmap_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/arborist/regmap/*.hpp)
set(_regmap_sdk_headers "")
foreach(_h IN LISTS _regmap_headers)
  get_filename_component(_name ${_h} NAME)
  file(READ ${_h} _text)
  string(REGEX REPLACE "#include \"\\.\\./\\.\\./\\.\\./([A-Za-z0-9_]+\\.def)\"" "#include \"\\1\"" _text "${_text}")
  if(_text MATCHES "#include \"\\.\\./")
    message(FATAL_ERROR "${_h}: an #include \"../...\" the SDK's copy cannot resolve")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_h})
  set(_old "")
  if(EXISTS ${_regmap_sdk_dir}/${_name})
    file(READ ${_regmap_sdk_dir}/${_name} _old)
  endif()
  if(NOT _old STREQUAL _text)
    file(WRITE ${_regmap_sdk_dir}/${_name} "${_text}")
  endif()
  list(APPEND _regmap_sdk_headers ${_regmap_sdk_dir}/${_name})
endforeach()
install(FILES ${_regmap_sdk_headers} arborist_regs.def platform.def
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/arborist/regmap COMPONENT sdk)
# The same for the chip's package (component dev, cmake/ArboristPackage.cmake).
install(FILES ${_regmap_sdk_headers} arborist_regs.def platform.def
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/arborist/regmap COMPONENT dev)
