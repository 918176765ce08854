# Thin-plate / polyharmonic spline interpolation with a linear term (global).
adit_add_plugin(polyharmonic_spline SOURCES polyharmonic_spline.cpp plugin.cpp LIBRARIES Adit::interpolation)
