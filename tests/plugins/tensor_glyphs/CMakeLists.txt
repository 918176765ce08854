adit_add_test(test_tensor_glyphs
  SOURCES glyph_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/tensor_glyphs/glyph_shapes.cpp
          ${PROJECT_SOURCE_DIR}/plugins/tensor_glyphs/glyph_visualizer.cpp
  LIBRARIES Adit::viz)
target_include_directories(test_tensor_glyphs PRIVATE ${PROJECT_SOURCE_DIR}/plugins/tensor_glyphs)
