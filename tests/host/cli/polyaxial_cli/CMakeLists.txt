# `adit probe` end to end with a criterion in which sigma2 matters: the real
# program, solver, OBJ importer and Drucker-Prager plugin.
adit_add_test(test_cli_polyaxial SOURCES polyaxial_probe_test.cpp)
add_dependencies(test_cli_polyaxial adit bem_solver surface_io drucker_prager)
