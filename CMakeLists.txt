cmake_minimum_required(VERSION 3.21)
project(Adit VERSION 0.1.0 DESCRIPTION "3D stress analysis of underground excavations" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Hidden by default: only SDK classes and plugin entry points are exported
# (see docs/architecture.md and the toolchain notes on dlclose).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/third_party/cmake")
include(GNUInstallDirs)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(ADIT_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(ADIT_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/adit/plugins")

# Warnings for our own targets only; never a global flag.
option(ADIT_WARNINGS_AS_ERRORS "Fail the build on any compiler warning in Adit's own code" OFF)
add_library(adit_warnings INTERFACE)
target_compile_options(adit_warnings INTERFACE -Wall -Wextra
  $<$<BOOL:${ADIT_WARNINGS_AS_ERRORS}>:-Werror>)

# Sanitizers apply to every target, plugins included: a plugin built without
# them would hide its own errors and report false ones across the boundary.
set(ADIT_SANITIZERS "" CACHE STRING
  "Comma-separated sanitizers for the whole build, e.g. address,undefined (empty: none)")
if(ADIT_SANITIZERS)
  add_compile_options(-fsanitize=${ADIT_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ADIT_SANITIZERS})
endif()

include(CTest)

add_subdirectory(sdk)
add_subdirectory(host)
add_subdirectory(plugins)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
