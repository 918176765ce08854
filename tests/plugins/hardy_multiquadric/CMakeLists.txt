# The multiquadric's sources are compiled in; the built plugin itself is
# checked by `adit conformance` (tests/host/core/conformance).
set(dir ${PROJECT_SOURCE_DIR}/plugins/hardy_multiquadric)
adit_add_test(test_hardy_multiquadric
  SOURCES hardy_multiquadric_test.cpp ${dir}/hardy_multiquadric.cpp ${dir}/partition_of_unity.cpp
  LIBRARIES Adit::interpolation)
target_include_directories(test_hardy_multiquadric PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/tests/plugins)
