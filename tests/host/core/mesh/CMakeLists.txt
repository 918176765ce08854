# Independent mesh checks shared by the meshers' tests (header only).
add_library(adit_mesh_invariants INTERFACE)
target_include_directories(adit_mesh_invariants INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_mesh_invariants INTERFACE Adit::sdk)
