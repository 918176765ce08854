# The criterion's source is compiled in; the built plugin itself is checked
# by `adit conformance` (see the test below).
adit_add_test(test_mohr_coulomb
  SOURCES mohr_coulomb_test.cpp ${PROJECT_SOURCE_DIR}/plugins/mohr_coulomb/mohr_coulomb.cpp
  LIBRARIES adit_core)
target_include_directories(test_mohr_coulomb PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mohr_coulomb)
