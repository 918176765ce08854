# adit_core: everything the command line and the desktop program share.
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)  # compressed VTK output (host/core/io)

file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT core_sources)
add_library(adit_core STATIC ${core_sources})
target_include_directories(adit_core PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(adit_core
  PUBLIC Adit::sdk Adit::viz nlohmann_json::nlohmann_json
  PRIVATE Boost::headers ZLIB::ZLIB ${CMAKE_DL_LIBS} adit_warnings
  # the mesh check every solve passes first (analysis/analysis_pipeline.cpp)
  adit_meshcheck)
target_compile_definitions(adit_core
  PRIVATE BOOST_DLL_USE_STD_FS
  ADIT_INSTALL_PLUGIN_DIR_REL="${ADIT_INSTALL_PLUGIN_DIR}"
  ADIT_INSTALL_BINDIR_REL="${CMAKE_INSTALL_BINDIR}"
  # the plugin probe for programs outside bin/ (tests); see probe_settings.cpp
  ADIT_BUILD_PLUGIN_PROBE="$<TARGET_FILE:adit-plugin-probe>")
