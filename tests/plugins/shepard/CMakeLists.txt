# Both Shepard interpolators, sources compiled in; the built plugin is
# checked by `adit conformance` (tests/host/core/conformance).
find_package(Eigen3 REQUIRED NO_MODULE)
set(dir ${PROJECT_SOURCE_DIR}/plugins/shepard)
adit_add_test(test_shepard
  SOURCES shepard_test.cpp ${dir}/inverse_distance.cpp ${dir}/quadratic_shepard.cpp
  LIBRARIES Adit::interpolation Eigen3::Eigen)
target_include_directories(test_shepard PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/tests/plugins)
