include(${PROJECT_SOURCE_DIR}/host/core/scalars/adit_scalars.cmake)
adit_add_test(test_marching_cubes
  SOURCES isosurface_test.cpp isosurface_visualizer_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/marching_cubes/isosurface_visualizer.cpp
  LIBRARIES adit_marching_cubes_algo adit_viz_scalars)
