find_package(Eigen3 REQUIRED NO_MODULE)
# Meshes, analytic solutions and solve helpers shared by the solver tests
# and the benchmarks in bench/bem.
add_library(adit_bem_testing STATIC test_meshes.cpp analytic_solutions.cpp solve_helpers.cpp)
target_include_directories(adit_bem_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_bem_testing PUBLIC adit_bem Eigen3::Eigen PRIVATE adit_warnings)
target_compile_options(adit_bem_testing PRIVATE -O2)

adit_add_test(test_bem_kernels SOURCES kernels_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_sphere SOURCES sphere_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_invariance SOURCES invariance_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_tunnel SOURCES tunnel_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_compressed SOURCES compressed_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_low_rank SOURCES low_rank_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_hmatrix SOURCES hmatrix_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_kelvin_batch SOURCES kelvin_batch_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_collocation_kernels SOURCES collocation_kernels_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_test_meshes SOURCES test_meshes_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_fast_field SOURCES fast_field_test.cpp LIBRARIES adit_bem_testing)
adit_add_test(test_bem_fast_loads SOURCES fast_loads_test.cpp LIBRARIES adit_bem_testing)
# The conformance battery registers itself from inside adit_core: link it whole.
adit_add_test(test_bem_conformance SOURCES solver_battery_test.cpp
  LIBRARIES adit_bem "$<LINK_LIBRARY:WHOLE_ARCHIVE,adit_core>")
adit_add_test(test_bem_solution_file SOURCES solution_file_test.cpp LIBRARIES adit_bem_testing)
