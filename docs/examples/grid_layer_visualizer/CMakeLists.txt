# An Adit visualizer built out of tree, against an installed Adit, on the
# SDK's support library Adit::viz (the code the bundled visualizers use):
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/adit/is/installed
#   cmake --build build
#   ADIT_PLUGIN_PATH=$PWD/build/plugins adit viz example.visualizer.grid_layer --input results/box.vti -o layer.vtp
cmake_minimum_required(VERSION 3.21)
project(GridLayerVisualizer VERSION 1.0.0 LANGUAGES CXX)

find_package(Adit 2.0 REQUIRED)

adit_add_plugin(grid_layer_visualizer
  SOURCES grid_layer_visualizer.cpp
  LIBRARIES Adit::viz
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)

# `cmake --install build` drops it where that Adit installation looks.
install(TARGETS grid_layer_visualizer LIBRARY DESTINATION ${ADIT_PLUGIN_INSTALL_DIR})
