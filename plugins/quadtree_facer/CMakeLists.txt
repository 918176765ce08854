# The facer as a static library (for the tests) and the plugin module. CGAL
# is confined to face_triangulation.cpp.
find_package(CGAL REQUIRED)
add_library(adit_quadtree_facer STATIC quadtree_facer.cpp face_geometry.cpp node_insertion.cpp face_triangulation.cpp)
target_include_directories(adit_quadtree_facer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_quadtree_facer PUBLIC Adit::meshing PRIVATE CGAL::CGAL adit_warnings)

adit_add_plugin(quadtree_facer SOURCES plugin.cpp LIBRARIES adit_quadtree_facer)
