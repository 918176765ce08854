adit_add_test(test_skin_mesher SOURCES skin_mesher_test.cpp LIBRARIES adit_skin_mesher adit_mesh_invariants)

# The mesher conformance battery (host/core/conformance/mesher_battery.cpp)
# run on the built plugin through `adit conformance`.
add_test(NAME "conformance: skin_mesher" COMMAND adit conformance $<TARGET_FILE:skin_mesher>)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
