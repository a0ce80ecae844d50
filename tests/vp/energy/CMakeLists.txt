# The energy, power and area model (vp/energy, docs/energy.md): its formulas over a plain Design
# (no SystemC), and its calibration against the paper's two design points (the presets' designs).
set_property(DIRECTORY PROPERTY LABELS energy)
arborist_test(energy_model_test SOURCES energy_model_test.cpp LIBS arborist_energy LABELS energy)
arborist_test(energy_calibration_test SOURCES energy_calibration_test.cpp LIBS arborist_vp_soc LABELS energy)
# The table holds what its derivation computes (energy_calibrate.cpp exits 1 otherwise).
add_test(NAME energy.calibration_derivation COMMAND arborist-energy-calibrate)
set_tests_properties(energy.calibration_derivation PROPERTIES LABELS energy TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "the table holds these values")
