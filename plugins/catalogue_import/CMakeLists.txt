# Seismic event catalogues from delimited text -> adit::PointSet. The reader
# is a static library for the tests; the plugin is a thin Importer around it.
# The cell splitting is Adit::viz's (<adit/viz/delimited_text.h>), shared
# with the array importer.
add_library(adit_catalogue_formats STATIC
  origin_time.cpp
  column_mapping.cpp
  catalogue_reader.cpp)
target_include_directories(adit_catalogue_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_catalogue_formats PUBLIC Adit::sdk Adit::viz PRIVATE adit_warnings)

adit_add_plugin(catalogue_import SOURCES catalogue_importer.cpp LIBRARIES adit_catalogue_formats Adit::viz)
