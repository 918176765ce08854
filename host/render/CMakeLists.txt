# adit_render: the render-engine interface, its OpenGL 3.3 backend and mock
# backend, colour maps, camera, overlays (colour bar, axis triad) and
# offscreen contexts (EGL surfaceless, hidden GLFW window).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(ImGui REQUIRED)

file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT render_sources)
add_library(adit_render STATIC ${render_sources})
target_include_directories(adit_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# GLM's experimental extensions are not used; radians everywhere.
target_compile_definitions(adit_render PUBLIC GLM_FORCE_RADIANS)
# adit_meshcheck: the mesh-check defect list the highlights draw (the
# desktop program runs the checks through it).
target_link_libraries(adit_render
  PUBLIC adit_core adit_meshcheck Adit::sdk glm::glm
  PRIVATE OpenGL::OpenGL OpenGL::EGL glfw ImGui::ImGui stb adit_warnings)
