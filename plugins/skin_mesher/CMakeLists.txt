# The skin mesher as a static library (for the tests) and the plugin module.
add_library(adit_skin_mesher STATIC skin_mesher.cpp section_matching.cpp)
target_include_directories(adit_skin_mesher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_skin_mesher PUBLIC Adit::meshing PRIVATE adit_warnings)

adit_add_plugin(skin_mesher SOURCES plugin.cpp LIBRARIES adit_skin_mesher)
