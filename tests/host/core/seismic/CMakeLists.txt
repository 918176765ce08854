# Event and energy density grids and origin times (host/core/seismic).
adit_add_test(seismic_test SOURCES event_density_test.cpp event_time_test.cpp LIBRARIES adit_core)
