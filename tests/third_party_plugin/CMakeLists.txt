# The third-party path end to end: install this build to a temporary prefix,
# build docs/examples/griffith_criterion (a criterion on Adit::sdk) and
# docs/examples/grid_layer_visualizer (a visualizer on Adit::viz) against it
# with find_package(Adit) in separate build trees, then have the installed
# `adit` list both plugins as loaded, pass them through `adit conformance`,
# solve a small model with the criterion and draw its grid with the
# visualizer through `adit viz`.
# In a sanitized build (tools/run-sanitized-tests.sh) the installed support
# libraries carry the sanitizers, so the examples are built with them too.
set(example_flags "")
if(ADIT_SANITIZERS)
  set(example_flags "-fsanitize=${ADIT_SANITIZERS}")
endif()
add_test(NAME third_party_plugin
  COMMAND ${CMAKE_COMMAND}
    -DADIT_BUILD_DIR=${PROJECT_BINARY_DIR}
    "-DEXAMPLE_FLAGS=${example_flags}"
    -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/docs/examples/griffith_criterion
    -DVIZ_EXAMPLE_DIR=${PROJECT_SOURCE_DIR}/docs/examples/grid_layer_visualizer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DASSETS_DIR=${PROJECT_SOURCE_DIR}/assets/examples
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/third_party_plugin_test.cmake)
set_tests_properties(third_party_plugin PROPERTIES TIMEOUT 300 LABELS "third-party")

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
