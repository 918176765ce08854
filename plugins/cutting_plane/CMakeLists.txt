include(${PROJECT_SOURCE_DIR}/host/core/scalars/adit_scalars.cmake)
adit_add_plugin(cutting_plane SOURCES plane_section.cpp cutting_plane_visualizer.cpp LIBRARIES adit_viz_scalars)
