adit_add_test(render_engine_test
  SOURCES colour_map_test.cpp camera_test.cpp mock_engine_test.cpp overlay_test.cpp
  LIBRARIES adit_render)

# Visual layers (with the adit.visualizer.wall_contours plugin when built) and picking.
adit_add_test(render_layers_test SOURCES visual_layers_test.cpp colour_bars_test.cpp LIBRARIES adit_render)
add_dependencies(render_layers_test wall_contours cutting_plane)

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

# --scale-bar draws in orthographic views (north) and nothing in the
# perspective iso view; --title auto names the file.
set(annot_dir ${PROJECT_BINARY_DIR}/tests/adit_render_annotations)
set(cylinder ${PROJECT_SOURCE_DIR}/assets/examples/surfaces/cylinder.obj)
add_test(NAME adit_render_scale_bar_and_title
  COMMAND sh -c "rm -rf '${annot_dir}' && mkdir -p '${annot_dir}' && cd '${annot_dir}' && A='$<TARGET_FILE:adit>' && \
$A render '${cylinder}' -o iso_bar.png --view iso --scale-bar --width 320 --height 200 && \
$A render '${cylinder}' -o iso.png --view iso --width 320 --height 200 && cmp iso.png iso_bar.png && \
$A render '${cylinder}' -o north_bar.png --view north --scale-bar --width 320 --height 200 && \
$A render '${cylinder}' -o north.png --view north --width 320 --height 200 && ! cmp -s north.png north_bar.png && \
$A render '${cylinder}' -o titled.png --view north --title auto --width 320 --height 200 && ! cmp -s north.png titled.png")
set_tests_properties(adit_render_scale_bar_and_title PROPERTIES TIMEOUT 60)

# A model whose excavation is built from its recipe by the mesher plugins,
# seen in plan.
set(model_out ${PROJECT_BINARY_DIR}/tests/adit_render_stope_plan.png)
add_test(NAME adit_render_model_plan
  COMMAND sh -c "rm -f '${model_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/stope.adit' -o '${model_out}' --view plan --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${model_out}' 25 75 10 70")
set_tests_properties(adit_render_model_plan PROPERTIES TIMEOUT 60)

# `adit render` with visual layers on a model: solved first through the
# solver plugin, then wall contours, a cutting plane and an isosurface,
# with no X display. Checked not blank in the centre of the picture.
set(layers_out ${PROJECT_BINARY_DIR}/tests/adit_render_sphere_layers.png)
add_test(NAME adit_render_layers
  COMMAND sh -c "rm -f '${layers_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' -o '${layers_out}' --width 640 --height 400 --layer adit.visualizer.wall_contours:field=sigma1,count=8 --layer adit.visualizer.cutting_plane:orientation=north-south,positions=0 --layer adit.visualizer.isosurface:field=sigma1,values=32,opacity=0.5 && '$<TARGET_FILE:gui_screenshot_check>' '${layers_out}' 25 75 10 70")
set_tests_properties(adit_render_layers PROPERTIES TIMEOUT 90)

# A result file of `adit solve` (walls.vtu) drawn with its default first
# display (wall contours of sigma1).
set(result_dir ${PROJECT_BINARY_DIR}/tests/adit_render_result)
set(result_out ${PROJECT_BINARY_DIR}/tests/adit_render_walls_vtu.png)
add_test(NAME adit_render_result_file
  COMMAND sh -c "rm -rf '${result_dir}' '${result_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' solve '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' --out '${result_dir}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${result_dir}/walls.vtu' -o '${result_out}' --view north --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${result_out}' 25 75 10 70")
set_tests_properties(adit_render_result_file PROPERTIES TIMEOUT 90)

# A layer naming an unknown parameter is refused with exit code 1.
add_test(NAME adit_render_bad_layer
  COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' -o '${PROJECT_BINARY_DIR}/tests/never.png' --layer adit.visualizer.wall_contours:no_such=1; test $? -eq 1")
set_tests_properties(adit_render_bad_layer PROPERTIES TIMEOUT 60)

# Mesh-check highlights and colour by quality: geometry (mock engine) and
# pictures through EGL surfaceless (check_highlights.png, check_quality.png).
adit_add_test(render_check_test
  SOURCES check_highlights_test.cpp quality_colouring_test.cpp check_render_test.cpp
  LIBRARIES adit_render)

# Order-independent transparency (EGL surfaceless): crossing transparent
# quads give the same picture in either submission order.
adit_add_test(render_transparency_test SOURCES transparency_test.cpp LIBRARIES adit_render)
# Samples per pixel: one really turns multisampling off; switching keeps
# the picture and the depth the transparent pass tests against.
adit_add_test(render_multisampling_test SOURCES multisampling_test.cpp LIBRARIES adit_render)

# The layer builder's cached input (with stored derived scalars) gives the
# same planes as the plugin on the datasets, and notices replaced data.
adit_add_test(render_layer_input_cache_test SOURCES layer_input_cache_test.cpp LIBRARIES adit_render)
add_dependencies(render_layer_input_cache_test cutting_plane wall_contours)

# Layers built in the background (the desktop program), with the hanging and
# throwing visualizers of the faulty fixture plugin.
adit_add_test(render_layer_background_test SOURCES layer_background_test.cpp LIBRARIES adit_render)
add_dependencies(render_layer_background_test cutting_plane faulty_runtime_plugin adit-plugin-probe)
target_compile_definitions(render_layer_background_test PRIVATE
  ADIT_FAULTY_RUNTIME_PLUGIN="$<TARGET_FILE:faulty_runtime_plugin>")

# A model's datasets read on opening, with their entries' importer parameters.
adit_add_test(render_dataset_loading_test SOURCES dataset_loading_test.cpp LIBRARIES adit_render)
add_dependencies(render_dataset_loading_test catalogue_import)

# The powerhouse solved through the plugins: exact cutting plane against the
# wall stresses where they meet, isosurface clipped at the walls.
find_package(CGAL REQUIRED)
adit_add_test(render_exact_planes_test SOURCES exact_planes_test.cpp LIBRARIES adit_render CGAL::CGAL)
add_dependencies(render_exact_planes_test cutting_plane marching_cubes bem_solver extrusion_mesher skin_mesher
                 quadtree_facer generalized_hoek_brown)

# Seismic events as spheres: filters, size laws, colouring and picking.
adit_add_test(render_events_test SOURCES event_layer_test.cpp LIBRARIES adit_render)
# The hsv_confidence legend's cells against the mapping, through OpenGL (EGL).
adit_add_test(render_confidence_legend_test SOURCES confidence_legend_test.cpp LIBRARIES adit_render)

# Events as impostor spheres through OpenGL (EGL): the picture against picking.
adit_add_test(render_sphere_impostors_test SOURCES sphere_impostors_test.cpp LIBRARIES adit_render)

# Sensors, rays and grid points through the array importer plugin, and
# .vti grids by the host's reader, as a model's datasets; velocity with
# confidence (HSV mapping, recoloured bands).
adit_add_test(render_array_datasets_test SOURCES array_datasets_test.cpp confidence_colours_test.cpp
  LIBRARIES adit_render)
add_dependencies(render_array_datasets_test array_import catalogue_import dxf_import cutting_plane)

# Level plans: the drawing at its elevation over a plan cutting plane.
adit_add_test(render_level_plans_test SOURCES level_plans_test.cpp LIBRARIES adit_render)
add_dependencies(render_level_plans_test array_import dxf_import cutting_plane)

# `adit render --level-plan` on the seismic example: the plan alone, drawn
# and not blank in the middle of the picture.
set(level_plan_out ${PROJECT_BINARY_DIR}/tests/adit_render_level_plan.png)
add_test(NAME adit_render_level_plan
  COMMAND sh -c "rm -f '${level_plan_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/powerhouse_seismic.adit' --level-plan 'level 10' -o '${level_plan_out}' --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${level_plan_out}' 25 75 10 70")
set_tests_properties(adit_render_level_plan PROPERTIES TIMEOUT 300)

# --level-plan solves only when the plan's field needs the solution: with a
# solver that does not exist, the velocity plan renders and the whole model
# and a sigma1 plan fail naming the solver.
add_test(NAME adit_render_level_plan_solves_only_for_stresses
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/level_plan_solve_test.py $<TARGET_FILE:adit>
          ${PROJECT_SOURCE_DIR}/assets/examples ${PROJECT_BINARY_DIR}/tests/level_plan_solve)
set_tests_properties(adit_render_level_plan_solves_only_for_stresses PROPERTIES TIMEOUT 300)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()

# Impostor spheres hidden behind others left out on a software renderer:
# which (no OpenGL), and that the picture does not change (EGL).
adit_add_test(render_sphere_occlusion_test SOURCES sphere_occlusion_test.cpp sphere_occlusion_picture_test.cpp
              LIBRARIES adit_render)
