adit_add_plugin(tensor_glyphs SOURCES glyph_shapes.cpp glyph_visualizer.cpp LIBRARIES Adit::viz)
