# The `adit plugins`, `adit conformance` and `adit import` commands, run as
# the built program against the registry's fixture plugins. Fixture folders
# come from generator expressions: tests/host/cli is configured before
# tests/host/core, where the fixtures are defined.
find_package(nlohmann_json REQUIRED)
adit_add_test(plugin_commands_test SOURCES plugin_commands_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES nlohmann_json::nlohmann_json Adit::sdk)
add_dependencies(plugin_commands_test adit good_plugin not_a_plugin other_sdk_plugin faulty_importer_plugin)
target_compile_definitions(plugin_commands_test PRIVATE
  ADIT_FIXTURE_PLUGIN_DIR="$<TARGET_FILE_DIR:good_plugin>"
  GOOD_PLUGIN="$<TARGET_FILE:good_plugin>"
  FAULTY_PLUGIN="$<TARGET_FILE:faulty_importer_plugin>"
  ADIT_CONFORMANCE_FIXTURE_DIR="$<TARGET_FILE_DIR:faulty_importer_plugin>")

# The same programs with deliberately faulty plugins on the plugin path
# (crashing, throwing and hanging fixtures of tests/host/core/plugins).
adit_add_test(faulty_plugin_commands_test SOURCES faulty_plugin_commands_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
add_dependencies(faulty_plugin_commands_test adit adit-plugin-probe good_plugin crashing_id_plugin
  crashing_register_plugin throwing_id_plugin faulty_runtime_plugin bem_solver mohr_coulomb surface_io)
target_compile_definitions(faulty_plugin_commands_test PRIVATE
  ADIT_FIXTURE_PLUGIN_DIR="$<TARGET_FILE_DIR:good_plugin>"
  ADIT_FAULTY_FIXTURE_DIR="$<TARGET_FILE_DIR:faulty_runtime_plugin>")

# The desktop program with the faulty plugins on the path (under xvfb-run, as
# tests/host/gui does): it starts and makes its picture; a visual layer whose
# visualizer crashes is named on stderr with exit code 70, and the unsaved
# edit made before it is in the recovery file.
set(faulty_gui_dir ${PROJECT_BINARY_DIR}/tests/faulty_plugin_gui)
set(faulty_gui "xvfb-run -a -s '-screen 0 1280x800x24' '$<TARGET_FILE:adit-gui>'")
set(faulty_gui_env "ADIT_PLUGIN_PATH=$<TARGET_FILE_DIR:faulty_runtime_plugin>")
file(WRITE ${faulty_gui_dir}/picture.script "view iso\npicture ${faulty_gui_dir}/picture.png 800 500\n")
add_test(NAME faulty_plugin_gui_starts_and_draws COMMAND sh -c
  "rm -rf '${faulty_gui_dir}/starts' && mkdir -p '${faulty_gui_dir}/starts' && rm -f '${faulty_gui_dir}/picture.png' && \
   ADIT_GUI_HOME='${faulty_gui_dir}/starts' XDG_CACHE_HOME='${faulty_gui_dir}/starts/cache' ${faulty_gui_env} \
   ${faulty_gui} --screenshot '${faulty_gui_dir}/starts/window.png' --frames 3 --script '${faulty_gui_dir}/picture.script' \
   '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' && \
   '$<TARGET_FILE:gui_screenshot_check>' '${faulty_gui_dir}/picture.png' 20 80 10 90 | grep -q '800x500, object'")
file(WRITE ${faulty_gui_dir}/crash.script "set material.E=41250.5\nanalyse\nlayer test.visualizer.crashing\n")
add_test(NAME faulty_plugin_gui_crash_is_named_and_the_edit_kept COMMAND sh -c
  "rm -rf '${faulty_gui_dir}/crash' && mkdir -p '${faulty_gui_dir}/crash' && \
   ADIT_GUI_HOME='${faulty_gui_dir}/crash' XDG_CACHE_HOME='${faulty_gui_dir}/crash/cache' ${faulty_gui_env} \
   ${faulty_gui} --screenshot '${faulty_gui_dir}/crash/window.png' --frames 10 --script '${faulty_gui_dir}/crash.script' \
   '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' 2> '${faulty_gui_dir}/crash/err.txt'; code=$?; \
   cat '${faulty_gui_dir}/crash/err.txt'; echo exit code $code; test $code -eq 70 && \
   grep -q \"adit-gui: plugin 'test.visualizer.crashing' ($<TARGET_FILE:faulty_runtime_plugin>) crashed in build (signal 11, Segmentation fault)\" '${faulty_gui_dir}/crash/err.txt' && \
   grep -l '41250.5' '${faulty_gui_dir}/crash'/recovery-*.adit")
set_tests_properties(faulty_plugin_gui_starts_and_draws faulty_plugin_gui_crash_is_named_and_the_edit_kept
  PROPERTIES TIMEOUT 120)

# A visual layer whose visualizer never returns builds off the GUI thread:
# while it hangs the model is saved (twice: while it builds and after a
# picture went on without it) and the program quits, all within seconds of
# the analysis; the picture names the layer it left out.
set(hang_dir ${faulty_gui_dir}/hanging)
# The run takes about 16 s; 60 s tells a hang cut short by the patience from
# one that is not (which the 180 s timeout stops). Sanitized (ASan + UBSan)
# the same run took 64-69 s on a loaded machine, so it gets 150 s.
set(hang_run_limit 60)
if(ADIT_SANITIZERS)
  set(hang_run_limit 150)
endif()
file(WRITE ${faulty_gui_dir}/hanging.script
  "analyse\nlayer test.visualizer.hanging\nlayer-show test.visualizer.hanging\nsave ${hang_dir}/while_building.adit\n"
  "picture ${hang_dir}/picture.png 640 400\nsave ${hang_dir}/after_picture.adit\nquit\n")
add_test(NAME faulty_plugin_gui_hanging_layer_leaves_save_and_quit COMMAND sh -c
  "rm -rf '${hang_dir}' && mkdir -p '${hang_dir}' && start=$(date +%s) && \
   ADIT_GUI_HOME='${hang_dir}' XDG_CACHE_HOME='${hang_dir}/cache' ${faulty_gui_env} \
   ${faulty_gui} --layer-patience 3 --script '${faulty_gui_dir}/hanging.script' \
   '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' 2> '${hang_dir}/err.txt'; code=$?; \
   seconds=$(( $(date +%s) - start )); cat '${hang_dir}/err.txt'; echo exit code $code after $seconds s; \
   test $code -eq 0 && test $seconds -lt ${hang_run_limit} && \
   grep -q \"picture ${hang_dir}/picture.png drawn without layer 'test.visualizer.hanging' (test.visualizer.hanging): its build does not return\" '${hang_dir}/err.txt' && \
   '$<TARGET_FILE:gui_screenshot_check>' '${hang_dir}/picture.png' 20 80 10 90 && \
   for saved in while_building after_picture; do grep -q '\"plugin\": \"test.visualizer.hanging\"' \"${hang_dir}/$saved.adit\" && \
     ADIT_PLUGIN_PATH='$<TARGET_FILE_DIR:faulty_runtime_plugin>' '$<TARGET_FILE:adit>' validate \"${hang_dir}/$saved.adit\" || exit 1; done")

# A visualizer that throws fails its layer with the plugin named in the
# log; the rest of the document is untouched and saved as it was.
set(throw_dir ${faulty_gui_dir}/throwing)
file(WRITE ${faulty_gui_dir}/throwing.script
  "analyse\nlayer test.visualizer.throwing\npicture ${throw_dir}/picture.png 640 400\nsave ${throw_dir}/saved.adit\nquit\n")
add_test(NAME faulty_plugin_gui_throwing_layer_is_named_and_the_document_kept COMMAND sh -c
  "rm -rf '${throw_dir}' && mkdir -p '${throw_dir}' && \
   ADIT_GUI_HOME='${throw_dir}' XDG_CACHE_HOME='${throw_dir}/cache' ${faulty_gui_env} \
   ${faulty_gui} --script '${faulty_gui_dir}/throwing.script' \
   '${PROJECT_SOURCE_DIR}/assets/examples/sphere.adit' 2> '${throw_dir}/err.txt'; code=$?; \
   cat '${throw_dir}/err.txt'; echo exit code $code; test $code -eq 0 && \
   grep -q \"adit-gui: layer 'test.visualizer.throwing' (test.visualizer.throwing): build failed on purpose\" '${throw_dir}/err.txt' && \
   '$<TARGET_FILE:gui_screenshot_check>' '${throw_dir}/picture.png' 20 80 10 90 && \
   grep -q '\"plugin\": \"test.visualizer.throwing\"' '${throw_dir}/saved.adit' && \
   ADIT_PLUGIN_PATH='$<TARGET_FILE_DIR:faulty_runtime_plugin>' '$<TARGET_FILE:adit>' validate '${throw_dir}/saved.adit'")
set_tests_properties(faulty_plugin_gui_hanging_layer_leaves_save_and_quit
  faulty_plugin_gui_throwing_layer_is_named_and_the_document_kept PROPERTIES TIMEOUT 180)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
