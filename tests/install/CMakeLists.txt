# The chip's package (cmake/ArboristPackage.cmake): installed, moved, and a bench outside the
# tree configured, built and run against it with find_package(arborist_vp).
add_test(NAME install.bench_builds_and_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_bench.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_GENERATOR})
set_tests_properties(install.bench_builds_and_runs PROPERTIES LABELS "install;rtl" TIMEOUT 300)
