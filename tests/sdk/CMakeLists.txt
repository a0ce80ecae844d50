# The firmware SDK (firmware/sdk/): installed, the template built out of the tree against it,
# and run on the VP. Needs the cross toolchain (arborist_add_firmware checked it).
if(ARBORIST_BUILD_FIRMWARE)
  add_test(NAME sdk.template_builds_and_runs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk_template.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:arborist-vp> ${CMAKE_CURRENT_BINARY_DIR}/template ${CMAKE_GENERATOR})
  set_tests_properties(sdk.template_builds_and_runs PROPERTIES LABELS sdk TIMEOUT 120)
endif()
