# Linear interpolation on the Delaunay tetrahedralization of the points
# (TetGen's library, Debian libtet1.5-dev).
find_library(TET_LIBRARY tet REQUIRED)
find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)
adit_add_plugin(delaunay_linear
  SOURCES delaunay_linear.cpp tetrahedralization.cpp plugin.cpp
  LIBRARIES Adit::interpolation ${TET_LIBRARY})
target_include_directories(delaunay_linear SYSTEM PRIVATE ${TET_INCLUDE_DIR})
