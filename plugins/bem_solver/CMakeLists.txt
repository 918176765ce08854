# The boundary-element solver. The numerical core is a static library so
# tests and benchmarks can link it directly; the plugin wraps it.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)  # the solution file (bem_solution_file.cpp)

add_library(adit_bem STATIC
  assembly.cpp
  bem_solution.cpp
  bem_solution_file.cpp
  bem_solver.cpp
  boundary_mesh.cpp
  chebyshev_box.cpp
  cluster_tree.cpp
  collocation_kernels.cpp
  compressed_system.cpp
  element_quadrature.cpp
  far_field_basis.cpp
  far_pairs.cpp
  fast_field.cpp
  fast_loads.cpp
  field_evaluator.cpp
  gmres.cpp
  hmatrix.cpp
  linear_solvers.cpp
  low_rank.cpp
  kelvin_batch.cpp
  parallel.cpp
  triangle_quadrature.cpp
  wall_stress.cpp)
target_include_directories(adit_bem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
# Adit::viz: the principal stresses every result shares (one convention).
target_link_libraries(adit_bem PUBLIC Adit::sdk Adit::viz Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json adit_warnings)
# The integration loops are the run time of a solve: vectorise them in the
# optimised build types; a Debug build stays unoptimised for the debugger.
# No errno from the math functions: a square root may then vectorise.
target_compile_options(adit_bem PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3> -fno-math-errno)
# The dense products of a solve (recompression, ACA's updates, the products
# of H) run twice as wide with AVX2 and FMA as with the SSE2 of plain
# x86-64. So the solver is compiled for x86-64-v3 (every x86 processor
# since about 2015 has it) when the build machine is one; the build falls
# back to plain x86-64 elsewhere. PUBLIC, so every translation unit linked
# with the solver (the plugin, its tests and benchmarks) instantiates
# Eigen for the same instructions: Eigen's inline functions mixed across
# instruction sets would disagree on alignment. No Eigen type crosses the
# SDK's headers, so other plugins load beside it whatever they were built
# for. No contraction of a * b + c into one fused step in our own code
# (Eigen's kernels use FMA explicitly): an expression then rounds the same
# in scalar and vectorised code, so a strip's batched far entries equal the
# dense assembly's to the last bit (test_bem_one_point_tractions).
option(ADIT_BEM_X86_64_V3 "Compile the BEM solver for x86-64-v3 (AVX2, FMA) when this machine runs it" ON)
if(ADIT_BEM_X86_64_V3)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs([[
    int main() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1; }
  ]] ADIT_HOST_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(ADIT_HOST_RUNS_X86_64_V3)
    target_compile_options(adit_bem PUBLIC -march=x86-64-v3 -ffp-contract=off)
  endif()
endif()

adit_add_plugin(bem_solver SOURCES plugin.cpp LIBRARIES adit_bem)
