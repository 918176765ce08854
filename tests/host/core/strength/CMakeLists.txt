adit_add_test(test_core_strength
  SOURCES failure_circle_test.cpp strength_factor_test.cpp strength_fields_test.cpp path_strength_factor_test.cpp
  LIBRARIES adit_core)

# The battery registers itself from its own archive member: link adit_core
# whole so it is kept (see host/core/conformance/battery.h).
adit_add_test(test_failure_criterion_battery
  SOURCES failure_criterion_battery_test.cpp
  LIBRARIES "$<LINK_LIBRARY:WHOLE_ARCHIVE,adit_core>")
# Its last test runs the shipped criteria through the whole conformance run.
add_dependencies(test_failure_criterion_battery mohr_coulomb hoek_brown generalized_hoek_brown drucker_prager)
