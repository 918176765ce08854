# The array readers (sensors, rays, grid points) on small files, and the
# built plugin loaded as a DatasetImporter. The plugin also passes `adit
# conformance` (tests/host/core/conformance) with the dataset samples.
adit_add_test(array_import_test
  SOURCES array_readers_test.cpp array_plugin_test.cpp
  LIBRARIES adit_array_formats Adit::viz ${CMAKE_DL_LIBS})
add_dependencies(array_import_test array_import)
# loaded_plugin.h: the plugin-load fixture in tests/plugins.
target_include_directories(array_import_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
