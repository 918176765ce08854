adit_add_test(render_engine_test
  SOURCES colour_map_test.cpp camera_test.cpp mock_engine_test.cpp overlay_test.cpp
  LIBRARIES adit_render)
