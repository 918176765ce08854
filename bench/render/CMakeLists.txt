# bench_render: orbiting frame time of the powerhouse example with wall
# contours, two cutting planes and an isosurface on the software renderer
# (prints figures; not a test). Needs the solver and visualizer plugins.
if(TARGET adit_render)
  add_executable(bench_render render_bench.cpp)
  target_link_libraries(bench_render PRIVATE adit_render adit_warnings)
  target_compile_definitions(bench_render PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
