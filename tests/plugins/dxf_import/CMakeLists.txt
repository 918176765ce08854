adit_add_test(dxf_import_test
  SOURCES real_drawings_test.cpp arcs_test.cpp placement_test.cpp errors_test.cpp plugin_load_test.cpp
  LIBRARIES adit_dxf_formats adit_meshcheck ${CMAKE_DL_LIBS})
add_dependencies(dxf_import_test dxf_import)
