# The polyharmonic spline's sources compiled in; the built plugin is checked
# by `adit conformance` (tests/host/core/conformance).
set(dir ${PROJECT_SOURCE_DIR}/plugins/polyharmonic_spline)
adit_add_test(test_polyharmonic_spline
  SOURCES polyharmonic_spline_test.cpp ${dir}/polyharmonic_spline.cpp
  LIBRARIES Adit::interpolation)
target_include_directories(test_polyharmonic_spline PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/tests/plugins)
