# Rendered pictures compared with stored reference PNGs (expected/) under
# the tolerance stated in image_comparison.h, through EGL surfaceless with
# no X display. On failure the actual and difference pictures are written
# as <build>/tests/reference_images_<name>.{actual,difference}.png.
# tools/update-reference-images.sh regenerates expected/ on purpose.
adit_add_test(render_reference_images_test SOURCES reference_images_test.cpp LIBRARIES adit_render stb)

add_executable(compare_reference_image compare_reference_image.cpp)
target_link_libraries(compare_reference_image PRIVATE stb adit_warnings)
set_target_properties(compare_reference_image PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# `adit render` of the bundled cylinder, seen looking north (orthographic: its
# outline is a rectangle, no top or bottom ellipse), with DISPLAY
# removed, against its reference.
set(reference_dir ${CMAKE_CURRENT_SOURCE_DIR}/expected)
set(cli_out ${PROJECT_BINARY_DIR}/tests/reference_images_cylinder_north.png)
add_test(NAME adit_render_matches_reference
  COMMAND sh -c "rm -f '${cli_out}' && env -u DISPLAY '$<TARGET_FILE:adit>' render '${PROJECT_SOURCE_DIR}/assets/examples/surfaces/cylinder.obj' -o '${cli_out}' --view north --width 320 --height 200 && '$<TARGET_FILE:compare_reference_image>' '${cli_out}' '${reference_dir}/cylinder_north.png' '${PROJECT_BINARY_DIR}/tests/reference_images_cylinder_north'")
set_tests_properties(adit_render_matches_reference PROPERTIES TIMEOUT 60)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
