# The written files read by VTK itself (python3-vtk9, ParaView's library):
# write_samples writes them, vtk_files_test.py reads them with VTK's readers,
# vtkContourFilter and vtkProbeFilter. Debian's python3-vtk9 is installed
# for the system Python, hence /usr/bin/python3 (not a python3 on PATH).
add_executable(vtk_write_samples write_samples.cpp)
target_link_libraries(vtk_write_samples PRIVATE adit_core adit_warnings)
set_target_properties(vtk_write_samples PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
add_test(NAME vtk_files_read_by_vtk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_files_test.py
                 $<TARGET_FILE:vtk_write_samples> ${CMAKE_CURRENT_BINARY_DIR}/samples)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
