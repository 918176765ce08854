# Time to mesh each example of assets/examples (target: under 1 s each).
add_executable(bench_meshing mesh_examples_bench.cpp)
target_link_libraries(bench_meshing PRIVATE adit_core adit_extrusion_mesher adit_skin_mesher adit_quadtree_facer adit_warnings)
target_compile_definitions(bench_meshing PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
