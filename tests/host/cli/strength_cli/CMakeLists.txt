find_package(nlohmann_json REQUIRED)
adit_add_test(test_cli_strength SOURCES strength_cli_test.cpp LIBRARIES adit_core nlohmann_json::nlohmann_json)
# The test runs the real program with the solver, the OBJ importer and the
# Mohr-Coulomb plugin.
add_dependencies(test_cli_strength adit bem_solver)
foreach(plugin surface_io mohr_coulomb)
  if(TARGET ${plugin})
    add_dependencies(test_cli_strength ${plugin})
  endif()
endforeach()
