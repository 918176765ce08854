adit_add_test(test_vtk_reader SOURCES vtk_reader_test.cpp LIBRARIES adit_core)

# A .vti written by VTK itself (python3-vtk9 in the test) in every data mode,
# through the reader and the document's dataset import.
adit_add_test(test_vtk_written_vti SOURCES vtk_written_vti_test.cpp LIBRARIES adit_render)
