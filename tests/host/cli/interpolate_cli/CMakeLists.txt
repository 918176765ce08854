# `adit interpolate` end to end: the real program and interpolator plugins,
# the written .vti read back with the host's reader.
adit_add_test(test_cli_interpolate
  SOURCES interpolate_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES adit_core)
add_dependencies(test_cli_interpolate adit hardy_multiquadric delaunay_linear)

# The .vti adit interpolate writes from a CSV grid, read and probed by VTK
# (python3-vtk9's vtkXMLImageDataReader and vtkProbeFilter) between nodes.
add_test(NAME interpolate_cli_vtk_probe
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_probe_test.py $<TARGET_FILE:adit>
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_probe)
set_tests_properties(interpolate_cli_vtk_probe PROPERTIES TIMEOUT 120)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
