# Adit::interpolation, the SDK's support library for interpolators: a k-d
# tree neighbour search (nanoflann), the dense radial-basis fit with its
# conditioning check (Eigen), and the checks on scattered data (sizes,
# finite numbers, duplicate points) with the data's typical spacing.
# Static, position independent and hidden like Adit::viz; headers install
# as <adit/interpolation/...>. nanoflann and Eigen are header-only and used
# only inside, so installed consumers need neither.
find_package(nanoflann REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
file(GLOB adit_interpolation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(SORT adit_interpolation_sources)
add_library(adit_interpolation STATIC ${adit_interpolation_sources})
add_library(Adit::interpolation ALIAS adit_interpolation)
target_include_directories(adit_interpolation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(adit_interpolation PUBLIC adit_sdk
  PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann> $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:adit_warnings>)
target_compile_features(adit_interpolation PUBLIC cxx_std_17)
target_compile_options(adit_interpolation PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
set_target_properties(adit_interpolation PROPERTIES
  EXPORT_NAME interpolation
  VERSION ${PROJECT_VERSION}
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

install(TARGETS adit_interpolation EXPORT AditTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/adit/interpolation DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adit)
