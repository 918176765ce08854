#!/usr/bin/env bash
# Installs Adit's Debian packages (as root), or prints the apt line and stops
# (as anyone else); then configures and builds into build/ (Ninja,
# RelWithDebInfo unless ADIT_BUILD_TYPE says otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ pkg-config
  libimgui-dev libstb-dev libglfw3-dev libglm-dev libeigen3-dev libboost-dev catch2
  libtet1.5-dev tetgen libnanoflann-dev libdxflib-dev nlohmann-json3-dev libcgal-dev libgmp-dev libmpfr-dev
  xvfb xauth fonts-dejavu-core libgl1-mesa-dri libegl-dev libegl-mesa0 libgles-dev
  clang libclang-rt-14-dev zlib1g-dev python3-vtk9 python3-numpy)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "setup: these Debian packages are missing; install them as root and run again:"
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}"
    exit 1
  fi
fi

build_dir=${ADIT_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${ADIT_BUILD_TYPE:-RelWithDebInfo}"
cmake --build "$build_dir" --parallel "$(nproc)"
