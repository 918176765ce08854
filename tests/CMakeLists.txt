# Tests mirror the source tree: tests/host/core, tests/plugins/<name>, ...
# Every folder (at any depth) with a CMakeLists.txt adds its own tests.
find_package(Catch2 REQUIRED)
include(Catch)

# adit_add_test(<name> SOURCES <files...> [LIBRARIES <targets...>])
function(adit_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain adit_warnings ${ARG_LIBRARIES})
  # Helpers several test folders share (tests/support).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ADIT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    ADIT_BUILD_PLUGIN_DIR="${ADIT_BUILD_PLUGIN_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # --warn NoTests: a case CTest names but Catch does not find (a name that
  # discovery split, at ';' for one) fails instead of passing having run nothing.
  # Kept results (docs/kept-results.md) off: tests must not write beside the
  # bundled examples nor race each other over them; the tests of kept
  # results switch them on for themselves.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
    PROPERTIES ENVIRONMENT "ADIT_KEPT_RESULTS=off")
endfunction()

# adit_tests_without_kept_results(): called at the end of a folder's list,
# switches kept results off for the tests it added with plain add_test (those
# that run a program or script rather than Catch cases), like the Catch tests.
function(adit_tests_without_kept_results)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    set_property(TEST "${test}" APPEND PROPERTY ENVIRONMENT "ADIT_KEPT_RESULTS=off")
  endforeach()
  set_property(GLOBAL APPEND PROPERTY ADIT_TESTS_WITHOUT_KEPT_RESULTS ${tests})
endfunction()

file(GLOB_RECURSE test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file ${test_lists})
  # A folder whose CMakeLists.txt declares its own project() is a separate
  # build that a test script configures (e.g. the clang fuzz build).
  file(STRINGS ${list_file} own_project REGEX "^[ \t]*project\\(")
  if(own_project)
    continue()
  endif()
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
  # CMake 3.25 cannot set a test's properties from here, so each folder with
  # plain add_test calls the function itself, last; a test it missed is named.
  get_property(plain_tests DIRECTORY ${dir} PROPERTY TESTS)
  get_property(kept_results_off GLOBAL PROPERTY ADIT_TESTS_WITHOUT_KEPT_RESULTS)
  foreach(test IN LISTS plain_tests)
    if(NOT test IN_LIST kept_results_off)
      message(FATAL_ERROR "${list_file}: test '${test}' comes after adit_tests_without_kept_results() "
        "or the list does not call it: end the list with it, so the test does not keep results "
        "beside the examples")
    endif()
  endforeach()
endforeach()
