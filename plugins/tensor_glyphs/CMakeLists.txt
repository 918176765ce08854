include(${PROJECT_SOURCE_DIR}/host/core/scalars/adit_scalars.cmake)
adit_add_plugin(tensor_glyphs SOURCES glyph_shapes.cpp glyph_visualizer.cpp LIBRARIES adit_viz_scalars)
