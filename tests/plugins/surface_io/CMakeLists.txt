# The writers are compiled in from source (not via adit_core) so these tests
# depend only on the readers and the writer they round-trip through.
adit_add_test(surface_io_test
  SOURCES obj_reader_test.cpp stl_reader_test.cpp off_reader_test.cpp
          axis_mapping_test.cpp round_trip_test.cpp plugin_load_test.cpp special_files_test.cpp
          ${PROJECT_SOURCE_DIR}/host/core/surface_writers/surface_writers.cpp
          ${PROJECT_SOURCE_DIR}/host/core/surface_writers/file_axes.cpp
          ${PROJECT_SOURCE_DIR}/host/core/model/atomic_write.cpp
  LIBRARIES adit_surface_formats ${CMAKE_DL_LIBS})
# loaded_plugin.h (in tests/plugins): the plugin-load fixture shared with dxf_import's tests.
target_include_directories(surface_io_test PRIVATE ${PROJECT_SOURCE_DIR}/host ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(surface_io_test surface_io)
