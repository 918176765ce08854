# bench_interpolation: each interpolator plugin with 10,000 scattered samples
# of Franke's 3D function onto a 64^3 grid (time, peak memory, RMS error),
# beside SciPy's RBFInterpolator (multiquadric, 50 neighbours) when
# python3-scipy is installed. Target: the localized Hardy multiquadric at
# least 10x faster than SciPy at equal or better RMS error.
add_executable(bench_interpolation interpolation_bench.cpp)
target_link_libraries(bench_interpolation PRIVATE adit_core adit_warnings)
add_dependencies(bench_interpolation hardy_multiquadric shepard polyharmonic_spline delaunay_linear)
target_compile_definitions(bench_interpolation PRIVATE
  SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scipy_rbf.py")
set_target_properties(bench_interpolation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
