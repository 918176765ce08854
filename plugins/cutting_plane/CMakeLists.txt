# CGAL (the conforming triangulation of exact planes) is confined to exact_section.cpp.
find_package(CGAL REQUIRED)
adit_add_plugin(cutting_plane SOURCES plane_section.cpp wall_section.cpp exact_section.cpp cutting_plane_visualizer.cpp
  LIBRARIES Adit::viz CGAL::CGAL)
