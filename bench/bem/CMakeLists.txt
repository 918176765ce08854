# Benchmarks of the boundary-element solver (not tests: they print figures).
if(TARGET adit_bem_testing)
  add_executable(bench_bem_sphere sphere_bench.cpp)
  target_link_libraries(bench_bem_sphere PRIVATE adit_bem_testing adit_warnings)
  add_executable(bench_bem_compressed compressed_bench.cpp)
  target_link_libraries(bench_bem_compressed PRIVATE adit_bem_testing adit_warnings)
endif()
