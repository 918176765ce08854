adit_add_test(meshcheck_test
  SOURCES topology_test.cpp quality_test.cpp intersections_test.cpp tetgen_opinion_test.cpp
          report_json_test.cpp
  LIBRARIES adit_meshcheck adit_surface_formats CGAL::CGAL)
