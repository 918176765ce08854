find_package(nlohmann_json REQUIRED)
adit_add_test(test_cli_solve SOURCES solve_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
# The test runs the real program with the solver and the OBJ importer.
add_dependencies(test_cli_solve adit bem_solver wall_contours)
if(TARGET surface_io)
  add_dependencies(test_cli_solve surface_io)
endif()
