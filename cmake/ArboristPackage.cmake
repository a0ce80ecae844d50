# The installed package for test benches outside the tree: `cmake --install <build> --prefix P
# [--component dev]` puts the TLM models' libraries, their headers (the blocks' interfaces among
# them), the RTL transactors with their Verilated models, and the RTL sources under P, with an
# exported CMake package: `find_package(arborist_vp)` gives the targets as arborist_vp::<name>,
# where <name> is the library's name without its `arborist_` or `arborist_vp_` prefix
# (arborist_vp_memory: arborist_vp::memory, arborist_rtl: arborist_vp::rtl). docs/install.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ARBORIST_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/arborist_vp)

# A target's include directories as the export wants them: each plain directory becomes a
# build-tree one; the install tree has one include/ for all. Directories inside the source tree
# are installed there (their headers); those inside the build tree (the Verilated models'
# headers, which no installed header includes) stay in the build tree.
function(_arborist_export_includes target install_headers)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(out "")
  foreach(d IN LISTS dirs)
    if(d MATCHES "^\\$<" OR NOT IS_ABSOLUTE "${d}")
      list(APPEND out "${d}")
    elseif(d MATCHES "^${PROJECT_BINARY_DIR}/")
      list(APPEND out "$<BUILD_INTERFACE:${d}>")
    elseif(d MATCHES "^${PROJECT_SOURCE_DIR}/")
      list(APPEND out "$<BUILD_INTERFACE:${d}>")
      if(install_headers)
        install(DIRECTORY ${d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
                FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
      endif()
    else()
      list(APPEND out "${d}")  # a dependency's own directory (Verilator's runtime headers)
    endif()
  endforeach()
  list(APPEND out "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  list(REMOVE_DUPLICATES out)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${out}")
endfunction()

# arborist_install_package(TARGETS <library>... [OWN_HEADERS <library>...] RTL_DIR <dir>)
#   OWN_HEADERS: libraries that install their headers themselves (the register map's
#   self-contained copies, vp/regmap/CMakeLists.txt).
function(arborist_install_package)
  cmake_parse_arguments(ARG "" "RTL_DIR" "TARGETS;OWN_HEADERS" ${ARGN})
  foreach(t IN LISTS ARG_TARGETS)
    if(t IN_LIST ARG_OWN_HEADERS)
      _arborist_export_includes(${t} OFF)
    else()
      _arborist_export_includes(${t} ON)
    endif()
    string(REGEX REPLACE "^arborist_(vp_)?" "" short ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  endforeach()
  install(TARGETS ${ARG_TARGETS} EXPORT arborist_vpTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(EXPORT arborist_vpTargets NAMESPACE arborist_vp:: DESTINATION ${ARBORIST_PACKAGE_DIR} COMPONENT dev)
  # The RTL sources, as the models were Verilated from them (rtl/README.md is their guide).
  install(DIRECTORY ${ARG_RTL_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/arborist_vp/rtl COMPONENT dev
          FILES_MATCHING PATTERN "*.sv" PATTERN "README.md" PATTERN "transactors" EXCLUDE)
  # The SystemC the libraries were built against: the package's default place to look for it.
  get_filename_component(systemc_dir "${SystemCLanguage_DIR}" ABSOLUTE)
  set(ARBORIST_SYSTEMC_DIR "${systemc_dir}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/arborist_vpConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/arborist_vpConfig.cmake
                                INSTALL_DESTINATION ${ARBORIST_PACKAGE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/arborist_vpConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/arborist_vpConfig.cmake ${PROJECT_BINARY_DIR}/arborist_vpConfigVersion.cmake
          DESTINATION ${ARBORIST_PACKAGE_DIR} COMPONENT dev)
endfunction()
