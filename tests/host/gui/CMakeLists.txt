set(gui_dir ${PROJECT_SOURCE_DIR}/host/gui)
find_package(Threads REQUIRED)
find_package(ImGui REQUIRED)

# The GUI's window-free state classes, compiled from the program's sources.
adit_add_test(gui_state_test
  SOURCES gui_state_test.cpp ${gui_dir}/log.cpp ${gui_dir}/recent_files.cpp
          ${gui_dir}/recovery.cpp ${gui_dir}/worker.cpp
  LIBRARIES Adit::sdk)
target_include_directories(gui_state_test PRIVATE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(gui_state_test PRIVATE Threads::Threads)

# The viewport's samples per pixel while the view moves and once it stops.
find_package(glm REQUIRED)
adit_add_test(gui_motion_quality_test
  SOURCES motion_quality_test.cpp ${gui_dir}/motion_quality.cpp
  LIBRARIES glm::glm)
target_include_directories(gui_motion_quality_test PRIVATE ${PROJECT_SOURCE_DIR}/host)

# The screenshot test: adit-gui under xvfb-run on the bundled example, then
# a check that the picture shows the model (not blank, not only background).
add_executable(gui_screenshot_check screenshot_check.cpp)
target_link_libraries(gui_screenshot_check PRIVATE adit_render adit_warnings)
set_target_properties(gui_screenshot_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# The sphere example once its surface file exists; until then the
# powerhouse example (built from its recipe by the mesher plugins).
set(examples ${PROJECT_SOURCE_DIR}/assets/examples)
if(EXISTS ${examples}/sphere.adit AND EXISTS ${examples}/surfaces/sphere.obj)
  set(screenshot_input ${examples}/sphere.adit)
elseif(EXISTS ${examples}/powerhouse.adit)
  set(screenshot_input ${examples}/powerhouse.adit)
else()
  set(screenshot_input --demo-mesh)  # a built-in test surface
endif()
# adit-gui tests in a 1280 x 800 virtual screen. gui_test runs the shell
# text COMMAND with @GUI@ standing for the program under xvfb-run;
# gui_screenshot_test writes SHOT after ARGS and checks that it shows the
# model (then runs any further shell text given). The program's recent
# files and recovery stay out of the user's home, in a folder of the
# test's own (tests run in parallel).
function(gui_test name timeout command)
  string(REPLACE "@GUI@" "xvfb-run -a -s '-screen 0 1280x800x24' '$<TARGET_FILE:adit-gui>'" command "${command}")
  add_test(NAME ${name} COMMAND sh -c "${command}")
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "ADIT_GUI_HOME=${PROJECT_BINARY_DIR}/tests/gui_home/${name}" TIMEOUT ${timeout})
endfunction()
function(gui_screenshot_test name timeout shot args)
  gui_test(${name} ${timeout}
    "rm -f '${shot}' && @GUI@ --screenshot '${shot}' ${args} && '$<TARGET_FILE:gui_screenshot_check>' '${shot}' ${ARGN}")
endfunction()

gui_screenshot_test(gui_screenshot 60 ${PROJECT_BINARY_DIR}/tests/gui_screenshot.png "--frames 5 ${screenshot_input}")

# The seismic example opened before its analysis: its layer of wall stresses
# waits for the results instead of failing the run (it said "the input has
# no excavation surfaces" and the unattended run exited 1), while its
# velocity plane on the imported grid draws.
gui_screenshot_test(gui_screenshot_seismic_before_analysis 120
  ${PROJECT_BINARY_DIR}/tests/gui_screenshot_seismic.png
  "--frames 5 ${PROJECT_SOURCE_DIR}/assets/examples/powerhouse_seismic.adit")

# The same after Analysis > Run on the sphere example: wall contours of
# sigma1 with their colour bar, and the values at the picked centre.
gui_screenshot_test(gui_screenshot_analysis 90 ${PROJECT_BINARY_DIR}/tests/gui_screenshot_analysis.png
  "--frames 8 --analyse --pick '${examples}/sphere.adit'")

# A report's pictures from one script and one analysis (docs/scripting.md):
# every `picture` line writes its own file, the first after `analyse` shows
# the results (wall contours), a far-field `set` updates them by
# superposition before the third; the three files differ.
set(report_dir ${PROJECT_BINARY_DIR}/tests/gui_script_report)
set(report_script ${PROJECT_BINARY_DIR}/tests/gui_script_report.script)
file(WRITE ${report_script} "analyse\nview iso\npicture ${report_dir}/walls.png 640 400\n"
  "view plan\npicture ${report_dir}/plan.png 640 400\n"
  "set field_stress.sigma1.magnitude=60\nview iso\npicture ${report_dir}/walls_60.png 640 400\n")
gui_test(gui_script_report 120
  "rm -rf '${report_dir}' && mkdir -p '${report_dir}' && @GUI@ --screenshot '${report_dir}/window.png' --frames 3 --script '${report_script}' '${examples}/sphere.adit' && for p in walls plan walls_60; do '$<TARGET_FILE:gui_screenshot_check>' \"${report_dir}/$p.png\" 20 80 10 90 || exit 1; done && ! cmp -s '${report_dir}/walls.png' '${report_dir}/plan.png' && ! cmp -s '${report_dir}/walls.png' '${report_dir}/walls_60.png'")

# Kept results in the desktop program (docs/kept-results.md): a first run
# analyses a copy of the sphere example and keeps its results; a second run
# opens it with them and, without `analyse`, draws the same picture to the
# byte; after a material edit on disk they are stale and the picture shows
# no results (it differs).
set(kept_dir ${PROJECT_BINARY_DIR}/tests/gui_kept_results)
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_kept_analyse.script "analyse\nview iso\npicture ${kept_dir}/solved.png 640 400\n")
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_kept_open.script
  "layer adit.visualizer.wall_contours\nview iso\npicture ${kept_dir}/kept.png 640 400\n")
gui_test(gui_kept_results 180
  "rm -rf '${kept_dir}' && mkdir -p '${kept_dir}/surfaces' && cp '${examples}/sphere.adit' '${kept_dir}/' && cp '${examples}/surfaces/sphere.obj' '${kept_dir}/surfaces/' && export ADIT_KEPT_RESULTS=on && @GUI@ --screenshot '${kept_dir}/w1.png' --frames 3 --script '${PROJECT_BINARY_DIR}/tests/gui_kept_analyse.script' '${kept_dir}/sphere.adit' && test -f '${kept_dir}/sphere.adit.results/kept.json' && @GUI@ --screenshot '${kept_dir}/w2.png' --frames 3 --script '${PROJECT_BINARY_DIR}/tests/gui_kept_open.script' '${kept_dir}/sphere.adit' && cmp '${kept_dir}/solved.png' '${kept_dir}/kept.png' && sed -i 's/\"E\": *[0-9.e+]*/\"E\": 31000/' '${kept_dir}/sphere.adit' && @GUI@ --screenshot '${kept_dir}/w3.png' --frames 3 --script '${PROJECT_BINARY_DIR}/tests/gui_kept_open.script' '${kept_dir}/sphere.adit' && ! cmp -s '${kept_dir}/solved.png' '${kept_dir}/kept.png'")

# Analysis > Line query and File > Export results through the script
# runner under xvfb-run: the CSV (a header and 31 rows), the graph and the
# exported files appear.
set(line_dir ${PROJECT_BINARY_DIR}/tests/gui_line_query)
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_line_query.script
  "analyse\nline-query 0,0,0 3,0,0 31 s1 ${line_dir}/line.csv ${line_dir}/line.png\nexport-results ${line_dir}/export\nshow line-query\n")
gui_test(gui_line_query 120
  "rm -rf '${line_dir}' && mkdir -p '${line_dir}' && @GUI@ --screenshot '${line_dir}/window.png' --frames 3 --script '${PROJECT_BINARY_DIR}/tests/gui_line_query.script' '${examples}/sphere.adit' && [ $(wc -l < '${line_dir}/line.csv') -eq 32 ] && test -s '${line_dir}/line.png' && test -s '${line_dir}/export/walls.vtu' && test -s '${line_dir}/export/plan.vti' && test -s '${line_dir}/export/box.vti'")

# The App's actions (no window: the viewport is never drawn).
adit_add_test(gui_app_test
  SOURCES app_test.cpp app_recovery_test.cpp app_analysis_test.cpp app_strength_test.cpp ${gui_dir}/app.cpp ${gui_dir}/app_analysis.cpp ${gui_dir}/viewport.cpp ${gui_dir}/log.cpp
          app_mesh_check_test.cpp ${gui_dir}/app_mesh_check.cpp
          ${gui_dir}/recent_files.cpp ${gui_dir}/recovery.cpp ${gui_dir}/worker.cpp
          ${gui_dir}/settings_paths.cpp
          app_modelling_test.cpp ${gui_dir}/modelling.cpp ${gui_dir}/work_plane_tool.cpp ${gui_dir}/script.cpp
          app_script_test.cpp ${gui_dir}/script_runner.cpp ${gui_dir}/script_settings.cpp ${gui_dir}/help_window.cpp
          ${gui_dir}/view_along.cpp
          app_model_errors_test.cpp ${gui_dir}/model_errors.cpp app_kept_results_test.cpp
          ${gui_dir}/viewport_overlay.cpp ${gui_dir}/motion_quality.cpp ${gui_dir}/opaque_image.cpp
          app_line_query_test.cpp ${gui_dir}/app_line_query.cpp ${gui_dir}/line_query.cpp
          app_interpolate_test.cpp app_interpolate_cancel_test.cpp ${gui_dir}/interpolate_form.cpp ${gui_dir}/script_interpolate.cpp
          app_pick_test.cpp ${gui_dir}/script_pick.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES adit_render adit_core ImGui::ImGui Threads::Threads)
target_include_directories(gui_app_test PRIVATE ${PROJECT_SOURCE_DIR}/host)
# The modelling tests import a DXF and mesh with the real plugins; the
# analysis, strength and mesh-check tests solve, apply Mohr-Coulomb and
# import OBJ surfaces with them.
add_dependencies(gui_app_test extrusion_mesher skin_mesher quadtree_facer dxf_import bem_solver mohr_coulomb
                 surface_io wall_contours cutting_plane)
# Analysis > Interpolate runs interpolator plugins and compares with `adit interpolate`.
add_dependencies(gui_app_test adit delaunay_linear shepard array_import)

# A Mohr-Coulomb material (cohesion 5 MPa, friction 30 deg) after Analysis >
# Run and a pick: the failure-envelope window with the picked state and its
# Mohr circle.
if(EXISTS ${examples}/surfaces/sphere.obj)
  gui_screenshot_test(gui_screenshot_envelope 90 ${PROJECT_BINARY_DIR}/tests/gui_screenshot_envelope.png
    "--frames 8 --analyse --pick '${CMAKE_CURRENT_SOURCE_DIR}/sphere_mohr_coulomb.adit'")
endif()

# Geometry > Check meshes on a model with real defects (a stope with a hole,
# a drift through its wall wound inward, long triangles) and defect row 0
# framed and highlighted: the Mesh check panel over the left of the
# viewport, the highlights in the x-ray view. The model is checked right of
# the panel (x 56%..85%), the panel in the default box.
set(check_shot ${PROJECT_BINARY_DIR}/tests/gui_screenshot_check.png)
gui_screenshot_test(gui_screenshot_check 90 ${check_shot}
  "--frames 8 --check --select 0 '${CMAKE_CURRENT_SOURCE_DIR}/mesh_defects.adit'"
  "&& '$<TARGET_FILE:gui_screenshot_check>' '${check_shot}' 56 85 12 60")

# View > Colour by quality (aspect ratio) on the same model, with its colour bar.
gui_screenshot_test(gui_screenshot_quality 90 ${PROJECT_BINARY_DIR}/tests/gui_screenshot_quality.png
  "--frames 5 --quality '${CMAKE_CURRENT_SOURCE_DIR}/mesh_defects.adit'")

# Modelling (gui/script.h): a drift drawn on the plan work plane, extruded
# and faced, a corner moved, then a path being drawn on a section (its
# grid and rubber band over the re-meshed part).
gui_screenshot_test(gui_screenshot_modelling 60 ${PROJECT_BINARY_DIR}/tests/gui_screenshot_modelling.png
  "--frames 8 --script '${CMAKE_CURRENT_SOURCE_DIR}/modelling.script'")

# --orbit-bench (bench/render/gui_orbit.sh) runs and reports; its figures
# are the benchmark's, not checked here.
gui_test(gui_orbit_bench_runs 60 "@GUI@ --orbit-bench 4 '${examples}/sphere.adit' | grep -q 'gui orbit frame .*(4 frames'")

# View > Save picture through a script's `picture` line: the sphere example
# written at 800 x 500 (not the viewport's size), the model centred in it.
set(picture_out ${PROJECT_BINARY_DIR}/tests/gui_picture.png)
set(picture_script ${PROJECT_BINARY_DIR}/tests/gui_picture.script)
file(WRITE ${picture_script} "view iso\npicture ${picture_out} 800 500\n")
gui_test(gui_save_picture 60
  "rm -f '${picture_out}' && @GUI@ --screenshot '${PROJECT_BINARY_DIR}/tests/gui_picture_window.png' --frames 3 --script '${picture_script}' '${examples}/sphere.adit' && '$<TARGET_FILE:gui_screenshot_check>' '${picture_out}' 20 80 10 90 | tee /dev/stderr | grep -q '800x500, object'")

# The Seismic controls (time window, playback, density layers, picking
# events) through the App and its script, on the seismic example.
target_sources(gui_app_test PRIVATE app_seismic_test.cpp ${gui_dir}/seismic_state.cpp ${gui_dir}/density_job.cpp
               ${gui_dir}/script_events.cpp)
add_dependencies(gui_app_test catalogue_import)


# Analysis > Interpolate through the script runner under xvfb-run: the
# seismic example's velocity samples (a CSV of points with a field column,
# its rows inside the openings, NaN, left out) around the powerhouse by Delaunay-linear and then by Shepard (two
# datasets, each on its own cutting plane), a picture of each, and the
# window open in the final screenshot. The values themselves are checked
# in gui_app_test against `adit interpolate`.
set(interp_dir ${PROJECT_BINARY_DIR}/tests/gui_interpolate)
set(interp_input "${interp_dir}/velocity.csv --field \"velocity (m/s)\"")
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_interpolate.script
  "interpolate ${interp_input} --plugin adit.interpolator.delaunay_linear --grid -15,-25,10,90,84,0,45,42,0\n"
  "view plan\npicture ${interp_dir}/delaunay.png 640 400\n"
  "interpolate ${interp_input} --plugin adit.interpolator.inverse_distance --param power=2 --grid -15,-25,10,90,84,0,45,42,0\n"
  "layer-hide adit.visualizer.cutting_plane\npicture ${interp_dir}/shepard.png 640 400\nshow interpolate\n")
gui_test(gui_interpolate 120
  "rm -rf '${interp_dir}' && mkdir -p '${interp_dir}' && grep -v NaN '${examples}/powerhouse_velocity.csv' > '${interp_dir}/velocity.csv' && @GUI@ --screenshot '${interp_dir}/window.png' --frames 3 --script '${PROJECT_BINARY_DIR}/tests/gui_interpolate.script' '${examples}/powerhouse.adit' && for p in delaunay shepard; do '$<TARGET_FILE:gui_screenshot_check>' \"${interp_dir}/$p.png\" || exit 1; done && ! cmp -s '${interp_dir}/delaunay.png' '${interp_dir}/shepard.png'")

# Level plans saved from the desktop program: the seismic example opened
# and saved by a scripted run, that file opened and saved again; both keep
# the example's level_plans entry (not its drawing and plane as a polyline
# set and a layer), and `adit render --level-plan` draws the saved file's
# plan. Without --screenshot (the example's wall contours layer reports
# that there are no results to contour before an analysis, which an
# unattended run counts as a failure): `quit` ends each run, and a line
# that fails leaves the program open until the test's timeout.
set(plan_dir ${PROJECT_BINARY_DIR}/tests/gui_level_plan_round_trip)
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_level_plan_save.script "save ${plan_dir}/saved.adit\nquit\n")
file(WRITE ${PROJECT_BINARY_DIR}/tests/gui_level_plan_save_again.script "save ${plan_dir}/again.adit\nquit\n")
gui_test(gui_level_plan_round_trip 120
  "rm -rf '${plan_dir}' && mkdir -p '${plan_dir}' && @GUI@ --script '${PROJECT_BINARY_DIR}/tests/gui_level_plan_save.script' '${examples}/powerhouse_seismic.adit' && @GUI@ --script '${PROJECT_BINARY_DIR}/tests/gui_level_plan_save_again.script' '${plan_dir}/saved.adit' && /usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/level_plan_round_trip.py' '${examples}/powerhouse_seismic.adit' '${plan_dir}/saved.adit' '${plan_dir}/again.adit' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${plan_dir}/saved.adit' --level-plan 'level 10' -o '${plan_dir}/level_10.png' --width 640 --height 400 && '$<TARGET_FILE:gui_screenshot_check>' '${plan_dir}/level_10.png' 25 75 10 70")

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
