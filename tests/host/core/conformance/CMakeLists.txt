# Conformance harness tests. The faulty fixture plugin breaks each contract
# on purpose; the good fixture of tests/host/core/plugins passes them all.
set(ADIT_CONFORMANCE_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixtures)

# Function scope: unsetting ADIT_INSTALL_PLUGIN_DIR keeps adit_add_plugin
# from installing the fixture.
function(adit_add_conformance_fixture name)
  unset(ADIT_INSTALL_PLUGIN_DIR)
  adit_add_plugin(${name} SOURCES fixtures/${name}.cpp OUTPUT_DIRECTORY ${ADIT_CONFORMANCE_FIXTURE_DIR})
endfunction()
adit_add_conformance_fixture(faulty_importer_plugin)

adit_add_test(conformance_test
  SOURCES conformance_runner_test.cpp isolated_call_test.cpp imported_data_checks_test.cpp
  LIBRARIES adit_core)
add_dependencies(conformance_test faulty_importer_plugin good_plugin layout_plugin)
target_compile_definitions(conformance_test PRIVATE
  FAULTY_PLUGIN="$<TARGET_FILE:faulty_importer_plugin>"
  GOOD_PLUGIN="$<TARGET_FILE:good_plugin>"
  LAYOUT_PLUGIN="$<TARGET_FILE:layout_plugin>")

# Every shipped plugin passes `adit conformance` (issue 2, section 7): one
# CTest per plugin library built into the build's plugin folder.
file(GLOB plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*)
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  get_property(plugin_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${plugin_targets})
    get_target_property(type ${target} TYPE)
    get_target_property(output_dir ${target} LIBRARY_OUTPUT_DIRECTORY)
    if(type STREQUAL "MODULE_LIBRARY" AND output_dir STREQUAL ADIT_BUILD_PLUGIN_DIR)
      add_test(NAME "conformance: ${target}" COMMAND adit conformance $<TARGET_FILE:${target}>)
    endif()
  endforeach()
endforeach()

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
