adit_add_test(render_engine_test
  SOURCES colour_map_test.cpp camera_test.cpp mock_engine_test.cpp overlay_test.cpp
  LIBRARIES adit_render)

# OpenGL through EGL surfaceless: needs Mesa but no X display.
adit_add_test(render_egl_test SOURCES egl_render_test.cpp LIBRARIES adit_render)
add_test(NAME render_glfw_hidden
  COMMAND xvfb-run -a -s "-screen 0 640x480x24" $<TARGET_FILE:render_egl_test> "[.glfw]")
set_tests_properties(render_glfw_hidden PROPERTIES TIMEOUT 60)
