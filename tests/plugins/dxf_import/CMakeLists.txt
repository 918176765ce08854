adit_add_test(dxf_import_test
  SOURCES real_drawings_test.cpp arcs_test.cpp placement_test.cpp errors_test.cpp plugin_load_test.cpp
          ellipse_test.cpp spline_test.cpp binary_dxf_test.cpp
  LIBRARIES adit_dxf_formats adit_meshcheck ${CMAKE_DL_LIBS})
add_dependencies(dxf_import_test dxf_import)
# loaded_plugin.h: the plugin-load fixture shared with surface_io's tests.
target_include_directories(dxf_import_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
