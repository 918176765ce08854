# `adit interpolate` end to end: the real program and interpolator plugins,
# the written .vti read back with the host's reader.
adit_add_test(test_cli_interpolate
  SOURCES interpolate_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/host/cli/plugin_commands/run_adit.cpp
  LIBRARIES adit_core)
target_include_directories(test_cli_interpolate PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/cli/plugin_commands)
add_dependencies(test_cli_interpolate adit hardy_multiquadric delaunay_linear)
