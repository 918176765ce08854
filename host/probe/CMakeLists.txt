# `adit-plugin-probe`: runs a plugin library's code for the first time in a
# process of its own (see main.cpp), installed beside `adit`.
add_executable(adit-plugin-probe main.cpp)
target_link_libraries(adit-plugin-probe PRIVATE adit_core adit_warnings)
install(TARGETS adit-plugin-probe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
