# The host: core (document, undo, plugin registry, model files, conformance),
# the command-line front end `adit`, the render engine and the desktop
# program `adit-gui`. Each folder adds its own targets.
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(gui)
