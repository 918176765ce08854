adit_add_test(test_result_memory SOURCES result_memory_test.cpp LIBRARIES adit_core)
# Kept results with the real solver plugin.
adit_add_test(test_kept_results SOURCES kept_results_test.cpp LIBRARIES adit_core)
add_dependencies(test_kept_results bem_solver)
