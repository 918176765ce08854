find_package(CGAL REQUIRED)
adit_add_test(test_cutting_plane
  SOURCES cutting_plane_test.cpp exact_section_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/plane_section.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/wall_section.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/exact_section.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/wall_values.cpp
          ${PROJECT_SOURCE_DIR}/plugins/cutting_plane/cutting_plane_visualizer.cpp
  LIBRARIES Adit::viz CGAL::CGAL)
target_include_directories(test_cutting_plane PRIVATE ${PROJECT_SOURCE_DIR}/plugins/cutting_plane)
