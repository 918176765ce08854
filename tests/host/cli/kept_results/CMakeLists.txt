find_package(nlohmann_json REQUIRED)
adit_add_test(test_cli_kept_results SOURCES kept_results_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
# The real program with the solver, the OBJ importer and the visualizers drawn.
add_dependencies(test_cli_kept_results adit bem_solver surface_io wall_contours cutting_plane marching_cubes)
