# Shepard interpolators: inverse-distance weighting and Franke and Nielson's
# modified quadratic Shepard method.
find_package(Eigen3 REQUIRED NO_MODULE)
adit_add_plugin(shepard
  SOURCES inverse_distance.cpp quadratic_shepard.cpp plugin.cpp
  LIBRARIES Adit::interpolation Eigen3::Eigen)
