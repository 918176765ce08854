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
  parallel.cpp
  triangle_quadrature.cpp
  wall_stress.cpp)
target_include_directories(adit_bem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
# Adit::viz: the principal stresses every result shares (one convention).
target_link_libraries(adit_bem PUBLIC Adit::sdk Adit::viz Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json adit_warnings)
# The integration loops are the run time of a solve: vectorise them in the
# optimised build types; a Debug build stays unoptimised for the debugger.
target_compile_options(adit_bem PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
set_target_properties(adit_bem PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

adit_add_plugin(bem_solver SOURCES plugin.cpp LIBRARIES adit_bem)
