# Plugin registry tests and their fixture plugins. The fixtures land in a
# test-only folder (never the real plugin folder) and are never installed.
set(ADIT_FIXTURE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixtures)

# adit_add_plugin installs whatever it builds when ADIT_INSTALL_PLUGIN_DIR is
# defined; unset here (function scope only) so `cmake --install` skips fixtures.
function(adit_add_fixture_plugin name)
  unset(ADIT_INSTALL_PLUGIN_DIR)
  set(folder ${ADIT_FIXTURE_PLUGIN_DIR})
  if(ARGC GREATER 1)
    set(folder ${ARGV1})
  endif()
  adit_add_plugin(${name} SOURCES fixtures/${name}.cpp OUTPUT_DIRECTORY ${folder})
  # Without GNU unique symbols (std::to_string's tables, for one) a library
  # can really be unloaded, which the keep-alive test observes.
  target_compile_options(${name} PRIVATE -fno-gnu-unique)
endfunction()

set(fixture_plugins good_plugin other_sdk_plugin newer_minor_plugin layout_plugin no_entry_plugin
    throwing_register_plugin throwing_constructor_plugin twin_plugin)
foreach(fixture ${fixture_plugins})
  adit_add_fixture_plugin(${fixture})
endforeach()

# Objects that throw standard exceptions, for the host-side proxies; in a
# folder of its own so the registry tests' fixture folder stays as it is.
set(ADIT_RESULTS_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/results_fixture)
adit_add_fixture_plugin(faulty_results_plugin ${ADIT_RESULTS_FIXTURE_DIR})

# Deliberately faulty plugins (crashing, throwing, hanging), in a folder of
# their own: scanning must survive them and the host must name them.
set(ADIT_FAULTY_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/faulty_fixtures)
set(faulty_fixture_plugins crashing_id_plugin crashing_register_plugin throwing_id_plugin faulty_runtime_plugin)
foreach(fixture ${faulty_fixture_plugins})
  adit_add_fixture_plugin(${fixture} ${ADIT_FAULTY_FIXTURE_DIR})
endforeach()
# Alone, since every probe of it waits for the probe's timeout.
set(ADIT_HANGING_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/hanging_fixture)
adit_add_fixture_plugin(hanging_register_plugin ${ADIT_HANGING_FIXTURE_DIR})

# A plain shared library, not a plugin: no handshake record, no entry point.
add_library(not_a_plugin SHARED fixtures/not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${ADIT_FIXTURE_PLUGIN_DIR})
target_link_libraries(not_a_plugin PRIVATE adit_warnings)

adit_add_test(plugin_registry_test
  SOURCES plugin_registry_test.cpp handshake_test.cpp standard_folders_test.cpp guarded_components_test.cpp
          test_folders.cpp
  LIBRARIES adit_core)
adit_add_test(parameter_parsing_test SOURCES parameter_parsing_test.cpp parameter_json_test.cpp LIBRARIES adit_core)
add_dependencies(plugin_registry_test ${fixture_plugins} not_a_plugin faulty_results_plugin)
target_compile_definitions(plugin_registry_test PRIVATE ADIT_RESULTS_FIXTURE_DIR="${ADIT_RESULTS_FIXTURE_DIR}")
target_compile_definitions(plugin_registry_test PRIVATE ADIT_FIXTURE_PLUGIN_DIR="${ADIT_FIXTURE_PLUGIN_DIR}")
target_compile_definitions(plugin_registry_test PRIVATE ADIT_INSTALL_PLUGIN_DIR_REL="${ADIT_INSTALL_PLUGIN_DIR}")

# Scanning and the probe with the faulty fixtures, the probe cache, and the
# marker of the plugin call in progress.
adit_add_test(faulty_plugin_test
  SOURCES faulty_plugin_test.cpp probe_cache_test.cpp plugin_call_marker_test.cpp test_folders.cpp
  LIBRARIES adit_core)
add_dependencies(faulty_plugin_test adit-plugin-probe good_plugin ${faulty_fixture_plugins} hanging_register_plugin)
target_compile_definitions(faulty_plugin_test PRIVATE
  ADIT_FIXTURE_PLUGIN_DIR="${ADIT_FIXTURE_PLUGIN_DIR}"
  ADIT_FAULTY_FIXTURE_DIR="${ADIT_FAULTY_FIXTURE_DIR}"
  ADIT_HANGING_FIXTURE_DIR="${ADIT_HANGING_FIXTURE_DIR}")
add_dependencies(plugin_registry_test adit-plugin-probe)

# The bundled plugins' ids against the documented scheme: needs every plugin.
adit_add_test(bundled_plugin_ids_test SOURCES bundled_ids_test.cpp LIBRARIES adit_core)
file(GLOB bundled_plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*)
foreach(dir ${bundled_plugin_dirs})
  get_filename_component(plugin ${dir} NAME)
  if(TARGET ${plugin})
    add_dependencies(bundled_plugin_ids_test ${plugin})
  endif()
endforeach()

# Importer choice when several list an extension, with the bundled CSV importers.
adit_add_test(importer_candidates_test SOURCES importer_candidates_test.cpp LIBRARIES adit_core)
add_dependencies(importer_candidates_test array_import catalogue_import)
