# The SDK's support library for interpolators (sdk/interpolation).
adit_add_test(test_interpolation
  SOURCES neighbour_search_test.cpp scattered_data_test.cpp
  LIBRARIES Adit::interpolation)
target_include_directories(test_interpolation PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)
