# `adit viz` writes the true values: the walls' and a cutting plane's .vtp
# read by VTK itself (python3-vtk9) against the walls.vtu and the grid that
# `adit solve` wrote for the same model.
add_test(NAME viz_polydata_true_values
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/true_values_test.py
                 $<TARGET_FILE:adit> ${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(viz_polydata_true_values PROPERTIES TIMEOUT 120)

# Values extrapolated next to the openings stay in their physical range: the
# powerhouse's strength-factor and principal-stress planes.
add_test(NAME viz_polydata_physical_range
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/physical_range_test.py
                 $<TARGET_FILE:adit> ${PROJECT_SOURCE_DIR}/assets/examples/powerhouse.adit
                 ${CMAKE_CURRENT_BINARY_DIR}/physical_range)
set_tests_properties(viz_polydata_physical_range PROPERTIES TIMEOUT 300)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
