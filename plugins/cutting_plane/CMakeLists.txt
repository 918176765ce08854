adit_add_plugin(cutting_plane SOURCES plane_section.cpp cutting_plane_visualizer.cpp LIBRARIES Adit::viz)
