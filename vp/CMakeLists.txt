# The virtual chip. One folder per subsystem: the register map (one source for VP and
# firmware), memory, platform peripherals, the host core, the ELF loader, the debugger link,
# and the SoC top that joins them (the accelerator's blocks follow in the next stage).
add_subdirectory(regmap)
add_subdirectory(common)
# The energy, power and area model (plain C++).
add_subdirectory(energy)
add_subdirectory(memory)
add_subdirectory(platform)
add_subdirectory(core)
add_subdirectory(loader)
add_subdirectory(debug)
# The accelerator (the paper's Fig. of the architecture): shared types, the KD-tree subsystem,
# Parallel-Query Retrieval, the toolbox (tree unit, min-connect, collision).
add_subdirectory(kdtree)
add_subdirectory(pqr)
add_subdirectory(toolbox)
add_subdirectory(lpe)
add_subdirectory(control)
# The RTL of blocks, Verilated, behind the same interfaces (rtl/).
add_subdirectory(${PROJECT_SOURCE_DIR}/rtl ${CMAKE_BINARY_DIR}/rtl)
add_subdirectory(accel)

add_library(arborist_vp_soc
  soc/src/core_runner.cpp
  soc/src/gdb_bridge.cpp
  soc/src/accel_monitor.cpp
  soc/src/arborist_soc.cpp
  soc/src/accel_params.cpp
  soc/src/plan_loader.cpp
  soc/src/run_result.cpp
  soc/src/output_file.cpp
  soc/src/accel_vcd.cpp
  soc/src/log_levels.cpp
  soc/src/energy_params.cpp
)
target_include_directories(arborist_vp_soc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/soc/include)
target_link_libraries(arborist_vp_soc
  PUBLIC arborist_vp_accel arborist_vp_core arborist_vp_memory arborist_vp_platform arborist_vp_debug arborist_vp_loader
         arborist_regmap arborist_workloads arborist_energy SystemC::systemc
  PRIVATE arborist_warnings)

add_executable(arborist-vp apps/arborist_vp_main.cpp)
target_link_libraries(arborist-vp PRIVATE arborist_vp_soc arborist_rtl arborist_warnings)

# `arborist-vp sweep|plot|explore`: the Python tools, beside the binary in the build tree (sweep/)
# and in the install tree (share/arborist-vp/sweep/), where arborist-vp finds them (docs/sweep.md,
# docs/explore.md). plot and explore import arborist_sweep from their own folder.
set(ARBORIST_VP_TOOLS apps/sweep/arborist_sweep.py apps/sweep/arborist_plot.py apps/sweep/arborist_explore.py)
foreach(tool ${ARBORIST_VP_TOOLS})
  get_filename_component(tool_name ${tool} NAME)
  configure_file(${tool} ${CMAKE_CURRENT_BINARY_DIR}/sweep/${tool_name} COPYONLY)
endforeach()
include(GNUInstallDirs)
install(TARGETS arborist-vp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT vp)
install(PROGRAMS ${ARBORIST_VP_TOOLS} DESTINATION ${CMAKE_INSTALL_DATADIR}/arborist-vp/sweep COMPONENT vp)
# The installed binary finds SystemC where it was linked from (.deps/, not installed).
set_target_properties(arborist-vp PROPERTIES INSTALL_RPATH "$<TARGET_FILE_DIR:SystemC::systemc>")
# The energy model's design points of the presets (docs/energy.md; tests/bench/energy_report.sh).
add_executable(arborist-energy-design-points energy/tools/energy_design_points.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/sc_main_stub.cpp)
target_link_libraries(arborist-energy-design-points PRIVATE arborist_vp_soc arborist_warnings)
