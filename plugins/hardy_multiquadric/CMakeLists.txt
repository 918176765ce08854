# Hardy multiquadric interpolation: global (one dense system) or localized
# (partition of unity over overlapping patches of nearest neighbours).
adit_add_plugin(hardy_multiquadric
  SOURCES hardy_multiquadric.cpp partition_of_unity.cpp plugin.cpp
  LIBRARIES Adit::interpolation)
