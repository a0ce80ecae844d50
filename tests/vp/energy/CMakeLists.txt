# The energy, power and area model (vp/energy, docs/energy.md): its formulas over a plain Design
# (no SystemC), and the presets' design points it predicts from their parameters.
set_property(DIRECTORY PROPERTY LABELS energy)
arborist_test(energy_model_test SOURCES energy_model_test.cpp LIBS arborist_energy LABELS energy)
arborist_test(energy_design_points_test SOURCES energy_design_points_test.cpp LIBS arborist_vp_soc LABELS energy)
# The tool lists the four designs, each with a positive area and power.
add_test(NAME energy.design_points COMMAND arborist-energy-design-points --blocks)
set_tests_properties(energy.design_points PROPERTIES LABELS energy TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "asic-tigris area_mm2 [0-9.]+ design_power_mw [0-9.]+.*arborist-accel area_mm2 [0-9.]+")
