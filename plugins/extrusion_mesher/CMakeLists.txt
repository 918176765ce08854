# Shared polyline helpers (also used by skin_mesher and the tests), the
# extrusion mesher as a static library for tests, and the plugin module.
add_library(adit_mesher_tools STATIC polyline_tools.cpp sweep_frames.cpp)
target_include_directories(adit_mesher_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_mesher_tools PUBLIC Adit::sdk PRIVATE adit_warnings)

add_library(adit_extrusion_mesher STATIC extrusion_mesher.cpp)
target_link_libraries(adit_extrusion_mesher PUBLIC adit_mesher_tools PRIVATE adit_warnings)

adit_add_plugin(extrusion_mesher SOURCES plugin.cpp LIBRARIES adit_extrusion_mesher)
