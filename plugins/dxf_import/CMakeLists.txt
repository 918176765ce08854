# DXF drawings on dxflib (binary DXF converted to its ASCII pairs first): polylines (with bulges), LINE/ARC chains, circles,
# ellipses and splines (B-spline / NURBS),
# polyface and polygon meshes and 3DFACEs, blocks and inserts, entity
# coordinate systems and $INSUNITS. The reader is a static library for the
# tests and the fuzz target; the plugin is a thin Importer around it.
find_package(Dxflib REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(adit_dxf_formats STATIC
  binary_dxf.cpp
  dxf_collector.cpp
  dxf_units.cpp
  transform.cpp
  arcs.cpp
  ellipse.cpp
  nurbs.cpp
  fit_interpolation.cpp
  line_chains.cpp
  dxf_flatten.cpp
  dxf_reader.cpp)
target_include_directories(adit_dxf_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_dxf_formats PUBLIC Adit::sdk Adit::viz PRIVATE Dxflib::Dxflib Eigen3::Eigen adit_warnings)

adit_add_plugin(dxf_import SOURCES dxf_importer.cpp LIBRARIES adit_dxf_formats)
