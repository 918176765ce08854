cmake_minimum_required(VERSION 3.21)
# One version number, defined once in sdk/include/adit/version.h: the SDK's,
# the CMake package's (sdk/CMakeLists.txt) and the programs'.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/adit/version.h adit_version_defines
     REGEX "^#define ADIT_SDK_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(part MAJOR MINOR PATCH)
  set(adit_version_${part} "")
  foreach(line ${adit_version_defines})
    if(line MATCHES "^#define ADIT_SDK_VERSION_${part} ([0-9]+)$")
      set(adit_version_${part} ${CMAKE_MATCH_1})
    endif()
  endforeach()
  if(adit_version_${part} STREQUAL "")
    message(FATAL_ERROR "sdk/include/adit/version.h defines no ADIT_SDK_VERSION_${part}")
  endif()
endforeach()
project(Adit VERSION ${adit_version_MAJOR}.${adit_version_MINOR}.${adit_version_PATCH} DESCRIPTION "3D stress analysis of underground excavations" LANGUAGES CXX)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/adit/version.h)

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
# Benchmarks have no tests; the sanitizer stage (tools/run-sanitized-tests.sh)
# leaves them out to stay within the CI time.
option(ADIT_BUILD_BENCHMARKS "Build the benchmark programs in bench/" ON)
if(ADIT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
