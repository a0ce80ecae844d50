# The firmware SDK: `cmake --install <build> --prefix <sdk> [--component sdk]` puts what a
# firmware developer's own project needs under <sdk> (README.md here is its guide, installed
# as share/arborist-sdk/README.md). vp/regmap/CMakeLists.txt installs the register map. The
# sources are installed, not objects: the developer's project compiles them with its flags.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_fw ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(_share ${CMAKE_INSTALL_DATADIR}/arborist-sdk)
set(_pkg lib/cmake/ArboristSDK)

install(DIRECTORY ${_fw}/hal/include/arborist/hal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/arborist
        COMPONENT sdk FILES_MATCHING PATTERN "*.hpp")
install(FILES ${_fw}/common/start.S ${_fw}/common/link.ld ${_fw}/common/uart_stdio.cpp ${_fw}/common/exit_tohost.cpp
        DESTINATION ${_share}/common COMPONENT sdk)
install(FILES ${_fw}/hal/src/trap_entry.S ${_fw}/hal/src/trap.cpp DESTINATION ${_share}/hal/src COMPONENT sdk)
install(FILES toolchain.cmake ${_fw}/cmake/riscv32-picolibc.cmake README.md DESTINATION ${_share} COMPONENT sdk)
install(FILES template/CMakeLists.txt template/main.cpp template/README.md DESTINATION ${_share}/template
        COMPONENT sdk)

write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ArboristSDKConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ArboristSDKConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ArboristSDKConfigVersion.cmake
              ${_fw}/cmake/ArboristFirmware.cmake ${_fw}/cmake/check_image.cmake ${_fw}/cmake/disassemble.cmake
        DESTINATION ${_pkg} COMPONENT sdk)
