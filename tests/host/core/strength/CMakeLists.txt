adit_add_test(test_core_strength
  SOURCES failure_circle_test.cpp strength_factor_test.cpp strength_fields_test.cpp
  LIBRARIES adit_core)
