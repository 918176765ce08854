# Adit::viz, the SDK's support library: what visualizers and importers share
# (grid sampling, derived scalars and principal stresses, contour bands and
# meshes, value lists, stored scalars, axis frames and file axis mappings).
# The host links it too, so a third-party plugin uses exactly the code the
# bundled ones do. Static and position independent: each plugin carries its
# own hidden copy, so no library has to be found at load time and a plugin
# never exports adit::viz names. Versioned with the Adit package
# (SameMajorVersion); headers install as <adit/viz/...>.
file(GLOB adit_viz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(SORT adit_viz_sources)
add_library(adit_viz STATIC ${adit_viz_sources})
add_library(Adit::viz ALIAS adit_viz)
target_include_directories(adit_viz PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(adit_viz PUBLIC adit_sdk PRIVATE $<BUILD_INTERFACE:adit_warnings>)
target_compile_features(adit_viz PUBLIC cxx_std_17)
set_target_properties(adit_viz PROPERTIES
  EXPORT_NAME viz
  VERSION ${PROJECT_VERSION}
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

install(TARGETS adit_viz EXPORT AditTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/adit/viz DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adit)
