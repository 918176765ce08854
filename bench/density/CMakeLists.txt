# bench_density: event and energy density grids (count and distribute) of
# the ToC2ME catalogue (from /work/shared) and of 100,000 synthetic events
# on a 128^3 grid: time and the totals check. Target: the real catalogue
# at 128^3 under 1 s.
add_executable(bench_density density_bench.cpp)
target_link_libraries(bench_density PRIVATE adit_core adit_catalogue_formats Adit::viz adit_warnings)
set_target_properties(bench_density PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
