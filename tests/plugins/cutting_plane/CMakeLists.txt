adit_add_test(test_cutting_plane
  SOURCES cutting_plane_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/plane_section.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/cutting_plane_visualizer.cpp
  LIBRARIES Adit::viz)
target_include_directories(test_cutting_plane PRIVATE ${PROJECT_SOURCE_DIR}/plugins/cutting_plane)
