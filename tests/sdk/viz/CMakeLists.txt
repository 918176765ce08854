# The support library Adit::viz (sdk/viz), as plugins and the host use it.
find_package(Eigen3 REQUIRED NO_MODULE)
adit_add_test(test_viz
  SOURCES principal_stress_test.cpp scalar_source_test.cpp grid_sampler_test.cpp contour_bands_test.cpp
          contour_mesh_test.cpp axes_test.cpp
  LIBRARIES Adit::viz Eigen3::Eigen)
