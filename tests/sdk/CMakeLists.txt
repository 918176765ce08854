adit_add_test(test_sdk SOURCES parameters_test.cpp parameter_reading_test.cpp fields_test.cpp LIBRARIES Adit::sdk)
