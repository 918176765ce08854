# The algorithm is a static library too, so tests and benchmarks call it
# directly without loading the plugin.
add_library(adit_marching_cubes_algo STATIC cube_topology.cpp isosurface.cpp)
target_include_directories(adit_marching_cubes_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_marching_cubes_algo PUBLIC Adit::sdk PRIVATE adit_warnings)
adit_add_plugin(marching_cubes SOURCES isosurface_visualizer.cpp
  LIBRARIES adit_marching_cubes_algo Adit::viz)
