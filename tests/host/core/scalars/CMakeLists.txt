include(${PROJECT_SOURCE_DIR}/host/core/scalars/adit_scalars.cmake)
find_package(Eigen3 REQUIRED NO_MODULE)
adit_add_test(test_scalars
  SOURCES principal_stress_test.cpp scalar_source_test.cpp grid_sampler_test.cpp contour_bands_test.cpp
          contour_mesh_test.cpp
  LIBRARIES adit_viz_scalars Eigen3::Eigen)
