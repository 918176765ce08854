adit_add_test(test_wall_contours
  SOURCES wall_contours_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/wall_contours/surface_values.cpp
          ${PROJECT_SOURCE_DIR}/plugins/wall_contours/wall_contours_visualizer.cpp
  LIBRARIES Adit::viz)
target_include_directories(test_wall_contours PRIVATE ${PROJECT_SOURCE_DIR}/plugins/wall_contours)
