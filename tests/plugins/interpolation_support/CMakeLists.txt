# The interpolator plugins' shared pieces (plugins/interpolation_support).
adit_add_test(test_interpolation_support
  SOURCES neighbour_search_test.cpp scattered_data_test.cpp
  LIBRARIES adit_interpolation_support)
target_include_directories(test_interpolation_support PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)
