# Adit::meshing, the SDK's support library for meshers: cleaning polylines,
# arc-length resampling that keeps corners, plane normals and the tiling of
# stacked rings into triangles, shared by the extrusion, skin and facer
# meshers. Static, position independent and hidden like Adit::viz (see
# viz/CMakeLists.txt); headers install as <adit/meshing/...>.
file(GLOB adit_meshing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(SORT adit_meshing_sources)
add_library(adit_meshing STATIC ${adit_meshing_sources})
add_library(Adit::meshing ALIAS adit_meshing)
target_include_directories(adit_meshing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(adit_meshing PUBLIC adit_sdk PRIVATE $<BUILD_INTERFACE:adit_warnings>)
target_compile_features(adit_meshing PUBLIC cxx_std_17)
set_target_properties(adit_meshing PROPERTIES
  EXPORT_NAME meshing
  VERSION ${PROJECT_VERSION}
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

install(TARGETS adit_meshing EXPORT AditTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/adit/meshing DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adit)
