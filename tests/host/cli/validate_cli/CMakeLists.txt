# Runs the built `adit validate` with the built criteria: plugin ids and
# parameters are checked against the real plugins' descriptions.
adit_add_test(test_cli_validate_plugins SOURCES validate_plugins_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp)
add_dependencies(test_cli_validate_plugins adit mohr_coulomb drucker_prager)
