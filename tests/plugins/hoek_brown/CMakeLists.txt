# The criterion's source is compiled in; the built plugin itself is checked
# by `adit conformance` (see the test below).
adit_add_test(test_hoek_brown
  SOURCES hoek_brown_test.cpp ${PROJECT_SOURCE_DIR}/plugins/hoek_brown/hoek_brown.cpp
  LIBRARIES adit_core)
target_include_directories(test_hoek_brown PRIVATE ${PROJECT_SOURCE_DIR}/plugins/hoek_brown)
