# Adit::interpolation, the SDK's support library for interpolators: a k-d
# tree neighbour search (nanoflann), the dense radial-basis fit with its
# conditioning check (Eigen), and the checks on scattered data (sizes,
# finite numbers, duplicate points) with the data's typical spacing.
# Static, position independent and hidden like Adit::viz; headers install
# as <adit/interpolation/...>. nanoflann and Eigen are header-only and used
# only inside, so installed consumers need neither.
find_package(nanoflann REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
adit_support_library(interpolation)
target_link_libraries(adit_interpolation
  PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann> $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_options(adit_interpolation PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
