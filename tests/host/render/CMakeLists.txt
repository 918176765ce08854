adit_add_test(render_engine_test
  SOURCES colour_map_test.cpp camera_test.cpp mock_engine_test.cpp overlay_test.cpp
  LIBRARIES adit_render)

# Visual layers (with the wall-contours plugin when built) and picking.
adit_add_test(render_layers_test SOURCES visual_layers_test.cpp LIBRARIES adit_render)

# OpenGL through EGL surfaceless: needs Mesa but no X display.
adit_add_test(render_egl_test SOURCES egl_render_test.cpp LIBRARIES adit_render)
add_test(NAME render_glfw_hidden
  COMMAND xvfb-run -a -s "-screen 0 640x480x24" $<TARGET_FILE:render_egl_test> "[.glfw]")
set_tests_properties(render_glfw_hidden PROPERTIES TIMEOUT 60)

# `adit render` with no X display at all (DISPLAY removed): EGL surfaceless.
# The picture is checked like the GUI screenshot, in a central box (percent
# of width and height) clear of the axis triad in the bottom-left corner.
set(render_out ${PROJECT_BINARY_DIR}/tests/adit_render_cylinder.png)
add_test(NAME adit_render_without_display
  COMMAND sh -c "rm -f '${render_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/surfaces/cylinder.obj' -o '${render_out}' --view north --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${render_out}' 25 75 10 70")
set_tests_properties(adit_render_without_display PROPERTIES TIMEOUT 60)

# A model whose excavation is built from its recipe by the mesher plugins,
# seen in plan.
set(model_out ${PROJECT_BINARY_DIR}/tests/adit_render_stope_plan.png)
add_test(NAME adit_render_model_plan
  COMMAND sh -c "rm -f '${model_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/stope.adit' -o '${model_out}' --view plan --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${model_out}' 25 75 10 70")
set_tests_properties(adit_render_model_plan PROPERTIES TIMEOUT 60)
