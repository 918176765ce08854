# Mohr-Coulomb failure criterion (cohesion, friction angle, tensile cutoff).
adit_add_plugin(mohr_coulomb SOURCES mohr_coulomb.cpp plugin.cpp)
