# adit-gui: the desktop program (Dear ImGui + GLFW + OpenGL 3.3). One
# concept per file; main.cpp only wires the window, the app and the loop.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(glfw3 REQUIRED)
find_package(ImGui REQUIRED)
find_package(Threads REQUIRED)

file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT gui_sources)
add_executable(adit-gui ${gui_sources})
target_include_directories(adit-gui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(adit-gui PRIVATE adit_render adit_core ImGui::ImGui glfw OpenGL::OpenGL stb
  Threads::Threads adit_warnings)
# Plugin libraries are first run in the probe, built beside adit-gui.
add_dependencies(adit-gui adit-plugin-probe)
install(TARGETS adit-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
