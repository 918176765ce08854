# `adit interpolate` end to end: the real program and interpolator plugins,
# the written .vti read back with the host's reader.
adit_add_test(test_cli_interpolate
  SOURCES interpolate_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES adit_core)
add_dependencies(test_cli_interpolate adit hardy_multiquadric delaunay_linear)
