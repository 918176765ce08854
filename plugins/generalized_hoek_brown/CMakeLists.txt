# The generalized Hoek-Brown failure criterion, 2002 edition (sigma_ci, GSI, m_i, D).
adit_add_plugin(generalized_hoek_brown SOURCES generalized_hoek_brown.cpp plugin.cpp)
