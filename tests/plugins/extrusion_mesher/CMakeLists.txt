adit_add_test(test_extrusion_mesher SOURCES extrusion_mesher_test.cpp
  LIBRARIES adit_extrusion_mesher adit_mesh_invariants)

# The mesher conformance battery runs on the built plugin as
# "conformance: extrusion_mesher", with every plugin's (tests/host/core/conformance).

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
