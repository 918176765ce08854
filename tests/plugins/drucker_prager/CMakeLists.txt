# The criterion's source is compiled in; the built plugin itself is checked
# by `adit conformance` (tests/host/core/strength).
adit_add_test(test_drucker_prager
  SOURCES drucker_prager_test.cpp ${PROJECT_SOURCE_DIR}/plugins/drucker_prager/drucker_prager.cpp
  LIBRARIES adit_core)
target_include_directories(test_drucker_prager PRIVATE ${PROJECT_SOURCE_DIR}/plugins/drucker_prager)
