# Drucker-Prager failure criterion matched to Mohr-Coulomb (sigma2-dependent).
adit_add_plugin(drucker_prager SOURCES drucker_prager.cpp plugin.cpp)
