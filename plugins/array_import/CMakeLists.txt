# A microseismic array's files (sensors, ray paths, grid points of velocity
# and confidence) from delimited text, as an SDK 2.2 DatasetImporter. The
# readers are a static library for the tests; the plugin is a thin importer
# around them. Cells are split by Adit::viz, as the catalogue importer does.
add_library(adit_array_formats STATIC
  table.cpp
  position_columns.cpp
  sensor_reader.cpp
  ray_reader.cpp
  grid_points.cpp)
target_include_directories(adit_array_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_array_formats PUBLIC Adit::sdk Adit::viz PRIVATE adit_warnings)

adit_add_plugin(array_import SOURCES array_importer.cpp LIBRARIES adit_array_formats Adit::viz)
