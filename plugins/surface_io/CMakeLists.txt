# Surface meshes (OBJ, STL ascii and binary, OFF) -> adit::TriangleSurface.
# The readers are a static library so tests and the fuzz targets call them
# directly; the plugin is a thin Importer around them. Axis texts are parsed
# by Adit::viz (<adit/viz/axes.h>), the same code `adit mesh --file-axes` uses.
add_library(adit_surface_formats STATIC
  text_source.cpp
  obj_reader.cpp
  stl_reader.cpp
  off_reader.cpp
  surface_reader.cpp)
target_include_directories(adit_surface_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_surface_formats PUBLIC Adit::sdk Adit::viz PRIVATE adit_warnings)

adit_add_plugin(surface_io SOURCES surface_importer.cpp LIBRARIES adit_surface_formats)
