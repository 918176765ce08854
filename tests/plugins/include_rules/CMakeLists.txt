# Plugins depend on the SDK only (issue 11): every #include under plugins/
# names <adit/...>, the standard library, a Debian dependency or the plugin's
# own folder, and no plugin target is compiled with an include folder in
# host/. The self test shows the checker fails on each kind of offence.
set(checker ${CMAKE_CURRENT_SOURCE_DIR}/check_plugin_includes.cmake)
add_test(NAME "include rules: plugins include only the SDK, the standard library and dependencies"
  COMMAND ${CMAKE_COMMAND} -DPLUGINS_DIR=${PROJECT_SOURCE_DIR}/plugins
    -DCOMPILE_COMMANDS=${PROJECT_BINARY_DIR}/compile_commands.json -DHOST_DIR=${PROJECT_SOURCE_DIR}/host
    -P ${checker})
add_test(NAME "include rules: the checker refuses bad includes"
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${checker} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/self_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_self_test.cmake)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
