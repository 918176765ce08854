# `adit render` of the seismic example with the event options: the events
# it reports shown are counted again from the CSV (Python), the pictures are
# read back by VTK's PNG reader (python3-vtk9) and show fewer event pixels
# for a narrower window; bad options are refused naming them.
add_test(NAME render_events_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_events_test.py $<TARGET_FILE:adit>
                 ${PROJECT_SOURCE_DIR}/assets/examples ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(render_events_cli PROPERTIES TIMEOUT 240)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
