# The original Hoek-Brown failure criterion (sigma_c, m, s).
adit_add_plugin(hoek_brown SOURCES hoek_brown.cpp plugin.cpp)
