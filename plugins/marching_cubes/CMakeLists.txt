# The algorithm is a static library too, so tests and benchmarks call it
# directly without loading the plugin. CGAL (clipping at the walls) is
# confined to opening_clip.cpp.
find_package(CGAL REQUIRED)
add_library(adit_marching_cubes_algo STATIC cube_topology.cpp isosurface.cpp opening_clip.cpp)
target_include_directories(adit_marching_cubes_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_marching_cubes_algo PUBLIC Adit::sdk PRIVATE CGAL::CGAL adit_warnings)
set_target_properties(adit_marching_cubes_algo PROPERTIES POSITION_INDEPENDENT_CODE ON)
adit_add_plugin(marching_cubes SOURCES isosurface_visualizer.cpp
  LIBRARIES adit_marching_cubes_algo Adit::viz)
