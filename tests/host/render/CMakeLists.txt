adit_add_test(render_engine_test
  SOURCES colour_map_test.cpp camera_test.cpp mock_engine_test.cpp overlay_test.cpp
  LIBRARIES adit_render)

# OpenGL through EGL surfaceless: needs Mesa but no X display.
adit_add_test(render_egl_test SOURCES egl_render_test.cpp LIBRARIES adit_render)
