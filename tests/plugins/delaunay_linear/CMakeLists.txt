# Delaunay-linear interpolation, sources compiled in (TetGen linked); the
# built plugin is checked by `adit conformance` (tests/host/core/conformance).
find_library(TET_LIBRARY tet REQUIRED)
find_path(TET_INCLUDE_DIR tetgen.h REQUIRED)
set(dir ${PROJECT_SOURCE_DIR}/plugins/delaunay_linear)
adit_add_test(test_delaunay_linear
  SOURCES delaunay_linear_test.cpp ${dir}/delaunay_linear.cpp ${dir}/tetrahedralization.cpp
  LIBRARIES Adit::interpolation ${TET_LIBRARY})
target_include_directories(test_delaunay_linear PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/tests/plugins)
target_include_directories(test_delaunay_linear SYSTEM PRIVATE ${TET_INCLUDE_DIR})
