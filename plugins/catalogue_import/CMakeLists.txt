# Seismic event catalogues from delimited text -> adit::PointSet. The reader
# is a static library for the tests; the plugin is a thin Importer around it.
add_library(adit_catalogue_formats STATIC
  delimited_text.cpp
  origin_time.cpp
  column_mapping.cpp
  catalogue_reader.cpp)
target_include_directories(adit_catalogue_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_catalogue_formats PUBLIC Adit::sdk PRIVATE adit_warnings)

adit_add_plugin(catalogue_import SOURCES catalogue_importer.cpp LIBRARIES adit_catalogue_formats Adit::viz)
