# vti_write_bench: write time and size of a 128^3 result grid (stress
# tensor, displacement, principal stresses and directions, one opening),
# binary (appended zlib, the default) against ASCII.
add_executable(vti_write_bench vti_write_bench.cpp)
target_link_libraries(vti_write_bench PRIVATE adit_core adit_warnings)
set_target_properties(vti_write_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
