#!/bin/sh
# The desktop program's orbiting frame, whole: adit-gui in a 1280 x 800
# window under xvfb-run (Mesa llvmpipe), the powerhouse example analysed,
# with wall contours, two cutting planes and an isosurface
# (gui_orbit.script); a full turn in 36 frames, each timed from its events
# to the finished swap. Prints the figures; the target is under 33 ms.
#
#   sh bench/render/gui_orbit.sh [BUILD_DIR]     (default: build)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
ADIT_GUI_HOME="$home" xvfb-run -a -s '-screen 0 1280x800x24' "$build/bin/adit-gui" --analyse \
  --script "$here/gui_orbit.script" --orbit-bench 36 "$root/assets/examples/powerhouse.adit"
