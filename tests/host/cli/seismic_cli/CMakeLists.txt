# `adit import` and `adit density` of event catalogues, the .vti files read
# back by VTK itself (python3-vtk9, hence /usr/bin/python3) and checked
# against NumPy.
add_test(NAME seismic_cli_read_by_vtk
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/seismic_cli_test.py $<TARGET_FILE:adit>
                 ${CMAKE_CURRENT_BINARY_DIR}/out)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
