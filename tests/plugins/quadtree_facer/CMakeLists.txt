adit_add_test(test_quadtree_facer SOURCES quadtree_facer_test.cpp facing_closes_test.cpp
  LIBRARIES adit_quadtree_facer adit_extrusion_mesher adit_skin_mesher adit_mesh_invariants)

# The mesher conformance battery runs on the built plugin as
# "conformance: quadtree_facer", with every plugin's (tests/host/core/conformance).

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
