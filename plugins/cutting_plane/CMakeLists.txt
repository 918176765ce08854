# CGAL (the conforming triangulation of exact planes, the walls' values) is confined to
# exact_section.cpp and wall_values.cpp.
find_package(CGAL REQUIRED)
adit_add_plugin(cutting_plane SOURCES plane_section.cpp wall_section.cpp wall_values.cpp exact_section.cpp cutting_plane_visualizer.cpp
  LIBRARIES Adit::viz CGAL::CGAL)
