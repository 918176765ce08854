# Scattered samples onto a grid (host/core/interpolation), the code that
# `adit interpolate` and the desktop program's Interpolate window share,
# and the grid box text they both read (host/core/model/grid_text).
adit_add_test(test_core_interpolation SOURCES grid_interpolation_test.cpp scattered_samples_test.cpp LIBRARIES adit_core)
