include(${PROJECT_SOURCE_DIR}/host/core/scalars/adit_scalars.cmake)
adit_add_plugin(wall_contours SOURCES surface_values.cpp wall_contours_visualizer.cpp LIBRARIES adit_viz_scalars)
