find_package(Eigen3 REQUIRED NO_MODULE)

adit_add_test(test_core_model
  SOURCES orientation_test.cpp field_stress_test.cpp json_override_test.cpp atomic_write_test.cpp
          model_file_test.cpp model_errors_test.cpp migration_test.cpp boundary_ref_test.cpp
          model_plugin_check_test.cpp json_format_test.cpp level_plans_model_test.cpp
  LIBRARIES adit_core Eigen3::Eigen)

# Runs the built `adit validate` on good and bad models.
adit_add_test(test_cli_validate SOURCES validate_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp LIBRARIES adit_core)
add_dependencies(test_cli_validate adit)
