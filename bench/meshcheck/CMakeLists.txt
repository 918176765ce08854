# meshcheck_bench: the mesh checks on a ~200,000-triangle model (many
# icospheres), printing the time of each (target: intersections < 2 s).
add_executable(meshcheck_bench meshcheck_bench.cpp)
target_link_libraries(meshcheck_bench PRIVATE adit_meshcheck adit_surface_formats adit_warnings)
target_compile_definitions(meshcheck_bench PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(meshcheck_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
