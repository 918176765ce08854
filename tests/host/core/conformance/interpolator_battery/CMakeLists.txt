# The interpolator battery: a faulty fixture interpolator fails each check
# it breaks; the shipped interpolators pass (they also each have a
# `conformance: <plugin>` CTest, see ../CMakeLists.txt).
function(adit_add_interpolator_fixture name)
  unset(ADIT_INSTALL_PLUGIN_DIR)  # function scope: fixtures are not installed
  adit_add_plugin(${name} SOURCES ${name}.cpp OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
endfunction()
adit_add_interpolator_fixture(faulty_interpolator_plugin)

adit_add_test(test_interpolator_battery SOURCES interpolator_battery_test.cpp LIBRARIES adit_core)
# adit_core is static: keep the self-registering battery files.
target_link_options(test_interpolator_battery PRIVATE
  "LINKER:--whole-archive,$<TARGET_FILE:adit_core>,--no-whole-archive")
add_dependencies(test_interpolator_battery faulty_interpolator_plugin hardy_multiquadric delaunay_linear shepard)
target_compile_definitions(test_interpolator_battery PRIVATE
  FAULTY_INTERPOLATOR="$<TARGET_FILE:faulty_interpolator_plugin>"
  HARDY_MULTIQUADRIC="$<TARGET_FILE:hardy_multiquadric>"
  DELAUNAY_LINEAR="$<TARGET_FILE:delaunay_linear>"
  SHEPARD="$<TARGET_FILE:shepard>")
