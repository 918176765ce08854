# `adit`: the command-line front end. Each command is one file that
# registers itself (see command.h); main.cpp dispatches.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT cli_sources)
add_executable(adit ${cli_sources})
target_link_libraries(adit PRIVATE adit_core adit_warnings
  $<$<TARGET_EXISTS:adit_meshcheck>:adit_meshcheck>
  $<$<TARGET_EXISTS:adit_render>:adit_render>)
# Plugin libraries are first run in the probe, built beside adit.
add_dependencies(adit adit-plugin-probe)
install(TARGETS adit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# adit_core is static: link it whole so self-registering conformance batteries
# (files nothing else references) are kept.
target_link_options(adit PRIVATE "LINKER:--whole-archive,$<TARGET_FILE:adit_core>,--no-whole-archive")
