# The extrusion mesher as a static library for tests, and the plugin module.
# The polyline helpers it shares with the other meshers are the SDK's
# Adit::meshing.
add_library(adit_extrusion_mesher STATIC extrusion_mesher.cpp sweep_frames.cpp)
target_include_directories(adit_extrusion_mesher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_extrusion_mesher PUBLIC Adit::sdk Adit::meshing PRIVATE adit_warnings)

adit_add_plugin(extrusion_mesher SOURCES plugin.cpp LIBRARIES adit_extrusion_mesher)
