# The `adit plugins`, `adit conformance` and `adit import` commands, run as
# the built program against the registry's fixture plugins. Fixture folders
# come from generator expressions: tests/host/cli is configured before
# tests/host/core, where the fixtures are defined.
find_package(nlohmann_json REQUIRED)
adit_add_test(plugin_commands_test SOURCES plugin_commands_test.cpp run_adit.cpp
  LIBRARIES nlohmann_json::nlohmann_json Adit::sdk)
add_dependencies(plugin_commands_test adit good_plugin not_a_plugin other_sdk_plugin faulty_importer_plugin)
target_compile_definitions(plugin_commands_test PRIVATE
  ADIT_FIXTURE_PLUGIN_DIR="$<TARGET_FILE_DIR:good_plugin>"
  GOOD_PLUGIN="$<TARGET_FILE:good_plugin>"
  FAULTY_PLUGIN="$<TARGET_FILE:faulty_importer_plugin>"
  ADIT_CONFORMANCE_FIXTURE_DIR="$<TARGET_FILE_DIR:faulty_importer_plugin>")

# The same programs with deliberately faulty plugins on the plugin path
# (crashing, throwing and hanging fixtures of tests/host/core/plugins).
adit_add_test(faulty_plugin_commands_test SOURCES faulty_plugin_commands_test.cpp run_adit.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(faulty_plugin_commands_test adit adit-plugin-probe good_plugin crashing_id_plugin
  crashing_register_plugin throwing_id_plugin faulty_runtime_plugin bem_solver mohr_coulomb surface_io)
target_compile_definitions(faulty_plugin_commands_test PRIVATE
  ADIT_FIXTURE_PLUGIN_DIR="$<TARGET_FILE_DIR:good_plugin>"
  ADIT_FAULTY_FIXTURE_DIR="$<TARGET_FILE_DIR:faulty_runtime_plugin>")
