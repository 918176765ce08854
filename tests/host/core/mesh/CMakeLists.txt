# Independent mesh checks shared by the meshers' tests (header only).
add_library(adit_mesh_invariants INTERFACE)
target_include_directories(adit_mesh_invariants INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_mesh_invariants INTERFACE Adit::sdk)

# The assembly (weld, conform, orient) and the three examples, meshed with
# the meshers linked in directly and, once, through the plugin registry.
set(mesh_test_libraries adit_core adit_extrusion_mesher adit_skin_mesher adit_quadtree_facer adit_mesh_invariants)
if(TARGET adit_meshcheck)
  list(APPEND mesh_test_libraries adit_meshcheck)
endif()
adit_add_test(test_mesh_assembly SOURCES surface_weld_test.cpp boundary_conform_test.cpp examples_test.cpp
  boundary_of_test.cpp
  LIBRARIES ${mesh_test_libraries})
if(TARGET adit_meshcheck)
  target_compile_definitions(test_mesh_assembly PRIVATE ADIT_HAVE_MESHCHECK=1)
endif()
# The plugins must be built for the registry test.
add_dependencies(test_mesh_assembly extrusion_mesher skin_mesher quadtree_facer)

# `adit mesh` (host/cli/mesh_command.cpp) end to end on each example, in
# each output format.
foreach(example tunnel_ramp:obj stope:vtu powerhouse:stl)
  string(REPLACE ":" ";" pair ${example})
  list(GET pair 0 name)
  list(GET pair 1 format)
  add_test(NAME "adit mesh: ${name}.${format}"
    COMMAND adit mesh ${PROJECT_SOURCE_DIR}/assets/examples/${name}.adit -o ${PROJECT_BINARY_DIR}/tests/${name}.${format})
endforeach()

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
