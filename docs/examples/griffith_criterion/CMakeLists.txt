# An Adit failure criterion built out of tree, against an installed Adit:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/adit/is/installed
#   cmake --build build
#   ADIT_PLUGIN_PATH=$PWD/build/plugins adit plugins
cmake_minimum_required(VERSION 3.21)
project(GriffithCriterion VERSION 1.0.0 LANGUAGES CXX)

find_package(Adit 2.0 REQUIRED)

adit_add_plugin(griffith_criterion
  SOURCES griffith_criterion.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)

# `cmake --install build` drops it where that Adit installation looks.
install(TARGETS griffith_criterion LIBRARY DESTINATION ${ADIT_PLUGIN_INSTALL_DIR})
