adit_add_test(meshcheck_test
  SOURCES topology_test.cpp quality_test.cpp intersections_test.cpp tetgen_opinion_test.cpp
          report_json_test.cpp progress_test.cpp solve_gate_test.cpp
  LIBRARIES adit_meshcheck adit_surface_formats CGAL::CGAL)

# `adit check` end to end (the command lives in host/cli/check_command.cpp).
add_test(NAME meshcheck_check_command
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_command_test.sh $<TARGET_FILE:adit>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/check_command)

# The defect list the desktop program shows (host/meshcheck/defect_list.h).
adit_add_test(meshcheck_defect_list_test
  SOURCES defect_list_test.cpp
  LIBRARIES adit_meshcheck adit_surface_formats)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
