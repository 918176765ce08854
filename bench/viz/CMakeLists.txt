# Visualizer benchmarks on a 128^3 grid (print figures; not tests):
#   bench_viz          marching cubes and cutting-plane refresh, with VTK's
#                      flying edges for comparison when python3-vtk9 is
#                      installed (not a CI dependency)
#   bench_viz_ribbons  100 stress trajectory ribbons
# Each links one plugin's sources, since a program may hold one ADIT_PLUGIN.
if(TARGET adit_marching_cubes_algo AND TARGET adit_ribbons_algo)
  find_package(CGAL REQUIRED)  # the cutting plane's exact sections
  set(plane_dir ${PROJECT_SOURCE_DIR}/plugins/cutting_plane)
  add_executable(bench_viz viz_bench.cpp ${plane_dir}/plane_section.cpp ${plane_dir}/wall_section.cpp
    ${plane_dir}/wall_values.cpp ${plane_dir}/exact_section.cpp ${plane_dir}/cutting_plane_visualizer.cpp)
  target_include_directories(bench_viz PRIVATE ${plane_dir})
  target_link_libraries(bench_viz PRIVATE adit_marching_cubes_algo Adit::viz CGAL::CGAL adit_warnings)
  target_compile_definitions(bench_viz PRIVATE ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(bench_viz_ribbons ribbons_bench.cpp ${PROJECT_SOURCE_DIR}/plugins/trajectory_ribbons/ribbon_visualizer.cpp)
  target_link_libraries(bench_viz_ribbons PRIVATE adit_ribbons_algo adit_warnings)
  set_target_properties(bench_viz bench_viz_ribbons PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
