find_package(nlohmann_json REQUIRED)
adit_add_test(test_cli_import_geometry SOURCES import_geometry_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
# The real program with the DXF importer and the ramp example's meshers.
add_dependencies(test_cli_import_geometry adit dxf_import extrusion_mesher quadtree_facer)
