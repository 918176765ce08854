adit_add_plugin(wall_contours SOURCES surface_values.cpp wall_contours_visualizer.cpp LIBRARIES Adit::viz)
