# The energy, power and area model (docs/energy.md): plain C++, no SystemC. Its constants are
# one table, include/arborist/vp/energy/energy_table.hpp.
add_library(arborist_energy STATIC src/energy_model.cpp)
target_include_directories(arborist_energy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arborist_energy PRIVATE arborist_warnings)
