# The host: core (document, undo, plugin registry, model files, conformance),
# optional host libraries (meshcheck, render), the command-line front end
# `adit` and the desktop program `adit-gui`.
add_subdirectory(core)
foreach(lib meshcheck render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
add_subdirectory(probe)
add_subdirectory(cli)
add_subdirectory(gui)
