#!/bin/sh
# Regenerates the stored reference pictures of
# tests/host/render/reference_images/expected/ from the current renderer.
# Run it on purpose only, after a change meant to alter the pictures, then
# look at every picture before committing them.
#   tools/update-reference-images.sh [BUILD_DIR]   (default: build)
set -eu
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-"$source_dir/build"}
expected="$source_dir/tests/host/render/reference_images/expected"

cmake --build "$build_dir" --target render_reference_images_test compare_reference_image adit surface_io
# The test binary overwrites its references when asked to.
env -u DISPLAY ADIT_UPDATE_REFERENCE_IMAGES=1 "$build_dir/tests/render_reference_images_test" "[reference]"
# Same command line as the adit_render_matches_reference test.
env -u DISPLAY "$build_dir/bin/adit" render "$source_dir/assets/examples/surfaces/cylinder.obj" \
  -o "$expected/cylinder_north.png" --view north --width 320 --height 200
ls -l "$expected"
echo "Look at each picture above before committing it."
