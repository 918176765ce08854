# Generates the exact example meshes in assets/examples/surfaces/. Not part
# of the main build (the outputs are committed); run it when they change:
#   cmake -S tools/mesh_generators -B /tmp/mesh_generators -G Ninja
#   cmake --build /tmp/mesh_generators
#   /tmp/mesh_generators/generate_surfaces assets/examples/surfaces
cmake_minimum_required(VERSION 3.21)
project(AditMeshGenerators LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(generate_surfaces generate_surfaces.cpp shapes.cpp
  ${root}/host/core/surface_writers/surface_writers.cpp ${root}/host/core/model/atomic_write.cpp)
target_include_directories(generate_surfaces PRIVATE ${root}/sdk/include ${root}/host)
target_compile_options(generate_surfaces PRIVATE -Wall -Wextra)
