# The SDK: header-only interfaces and plain data (Adit::sdk) and the support
# libraries Adit::viz (viz/), Adit::meshing (meshing/) and
# Adit::interpolation (interpolation/). Depends on nothing of the host, ImGui
# or OpenGL; installs with an exported CMake package: find_package(Adit)
# gives all four.
add_library(adit_sdk INTERFACE)
add_library(Adit::sdk ALIAS adit_sdk)
target_include_directories(adit_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(adit_sdk INTERFACE cxx_std_17)
set_target_properties(adit_sdk PROPERTIES EXPORT_NAME sdk)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/AditPlugin.cmake)

# adit_support_library(<name>): the library Adit::<name> (target
# adit_<name>) from <folder>/src/*.cpp with headers <adit/<name>/...>, built
# the one way every support library is: static and position independent, so
# each plugin carries its own hidden copy and no library has to be found at
# load time, and a plugin never exports its names; versioned with the Adit
# package (SameMajorVersion). Called from the library's folder.
function(adit_support_library name)
  set(target adit_${name})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  list(SORT sources)
  add_library(${target} STATIC ${sources})
  add_library(Adit::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC adit_sdk PRIVATE $<BUILD_INTERFACE:adit_warnings>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS ${target} EXPORT AditTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/adit/${name} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/adit)
endfunction()

# The support libraries: Adit::viz (what visualizers and importers share),
# Adit::meshing (what meshers share) and Adit::interpolation (what
# interpolators share).
add_subdirectory(viz)
add_subdirectory(meshing)
add_subdirectory(interpolation)

install(TARGETS adit_sdk EXPORT AditTargets)
install(DIRECTORY include/adit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT AditTargets NAMESPACE Adit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Adit)

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/AditConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/AditConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Adit
  PATH_VARS ADIT_INSTALL_PLUGIN_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/AditConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/AditConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/AditConfigVersion.cmake
  cmake/AditPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Adit)
