# The third-party path end to end: install this build to a temporary prefix,
# build docs/examples/griffith_criterion against it with find_package(Adit)
# in a separate build tree, then have the installed `adit` list the new
# plugin as loaded, pass it through `adit conformance`, and (once `adit
# solve` writes strength factors) solve a small model with it.
add_test(NAME third_party_plugin
  COMMAND ${CMAKE_COMMAND}
    -DADIT_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/docs/examples/griffith_criterion
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DASSETS_DIR=${PROJECT_SOURCE_DIR}/assets/examples
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/third_party_plugin_test.cmake)
set_tests_properties(third_party_plugin PROPERTIES TIMEOUT 300 LABELS "third-party")
