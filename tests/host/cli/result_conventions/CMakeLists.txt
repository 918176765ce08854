# The principal directions in the files `adit solve` writes (walls.vtu and
# the grids), read by VTK itself (python3-vtk9): one convention everywhere.
add_test(NAME solve_principal_axes_convention
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/principal_axes_test.py
                 $<TARGET_FILE:adit> ${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(solve_principal_axes_convention PROPERTIES TIMEOUT 120)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
