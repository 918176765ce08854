find_package(CGAL REQUIRED)
adit_add_test(test_marching_cubes
  SOURCES isosurface_test.cpp isosurface_visualizer_test.cpp opening_clip_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/marching_cubes/isosurface_visualizer.cpp
  LIBRARIES adit_marching_cubes_algo Adit::viz CGAL::CGAL)
