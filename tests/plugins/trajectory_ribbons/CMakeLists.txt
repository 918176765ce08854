adit_add_test(test_trajectory_ribbons
  SOURCES ribbon_test.cpp ${PROJECT_SOURCE_DIR}/plugins/trajectory_ribbons/ribbon_visualizer.cpp
  LIBRARIES adit_ribbons_algo)
