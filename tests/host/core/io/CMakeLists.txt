adit_add_test(test_vtk_writer SOURCES vtk_writer_test.cpp LIBRARIES adit_core)
adit_add_test(test_result_set SOURCES result_set_test.cpp LIBRARIES adit_core)
