# adit_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>]
#                 [OUTPUT_DIRECTORY <dir>])
#
# Builds an Adit plugin: a shared module with hidden visibility, no undefined
# symbols, and no "lib" prefix, so <name>.so lands in OUTPUT_DIRECTORY (by
# default the in-tree build's plugin folder, else the current binary dir).
function(adit_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "adit_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Adit::sdk ${ARG_LIBRARIES})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_link_options(${name} PRIVATE -Wl,--no-undefined)
  # GNU unique symbols (from inline statics, e.g. in std::to_string) would
  # keep the library mapped forever; plugins must be unloadable.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  if(ARG_OUTPUT_DIRECTORY)
    set(out "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED ADIT_BUILD_PLUGIN_DIR)
    set(out "${ADIT_BUILD_PLUGIN_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${out}")
  if(TARGET adit_warnings)
    target_link_libraries(${name} PRIVATE adit_warnings)
  endif()
  # In-tree plugins install with Adit; test fixtures (own OUTPUT_DIRECTORY) do not.
  if(DEFINED ADIT_INSTALL_PLUGIN_DIR AND PROJECT_NAME STREQUAL "Adit" AND NOT ARG_OUTPUT_DIRECTORY)
    install(TARGETS ${name} LIBRARY DESTINATION ${ADIT_INSTALL_PLUGIN_DIR})
  endif()
endfunction()
