# Checks that plugins stand on the SDK alone (cmake -P this file):
#
#   -DPLUGINS_DIR=<dir>         every #include in <dir>/*/** (.h .hpp .cpp .cc
#                               .inl) names <adit/...>, a standard header, a
#                               header of a Debian dependency, or a header of
#                               the plugin's own folder (quoted, and found there)
#   -DCOMPILE_COMMANDS=<file>   no compile line of a plugin target (object
#   -DHOST_DIR=<dir>            files under plugins/ in the build tree) has an
#                               include directory <HOST_DIR> or below it
#
# Either check or both; fails listing every offence with its file.
cmake_minimum_required(VERSION 3.21)

set(standard_headers
  algorithm any array atomic bitset cassert cctype cerrno cfenv cfloat charconv chrono cinttypes
  climits clocale cmath codecvt complex condition_variable csetjmp csignal cstdarg cstddef cstdint
  cstdio cstdlib cstring ctime cuchar cwchar cwctype deque exception execution filesystem
  forward_list fstream functional future initializer_list iomanip ios iosfwd iostream istream
  iterator limits list locale map memory memory_resource mutex new numeric optional ostream queue
  random ratio regex scoped_allocator set shared_mutex sstream stack stdexcept streambuf string
  string_view system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set
  utility valarray variant vector)
# Debian packages the build depends on (see /work/shared/reference/toolchain.md):
# Eigen, CGAL (with GMP/MPFR), nlohmann-json, Boost, TetGen, dxflib, GLM, nanoflann.
set(dependency_patterns
  "^Eigen/" "^unsupported/Eigen/" "^CGAL/" "^gmpxx?\\.h$" "^mpfr\\.h$" "^nlohmann/" "^boost/"
  "^tetgen\\.h$" "^dl_[a-z_]+\\.h$" "^glm/" "^nanoflann\\.hpp$")

set(offences "")

function(allowed_system_header header result)
  set(${result} FALSE PARENT_SCOPE)
  if(header MATCHES "^adit/")
    set(${result} TRUE PARENT_SCOPE)
    return()
  endif()
  if(header IN_LIST standard_headers)
    set(${result} TRUE PARENT_SCOPE)
    return()
  endif()
  foreach(pattern ${dependency_patterns})
    if(header MATCHES "${pattern}")
      set(${result} TRUE PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

if(DEFINED PLUGINS_DIR)
  if(NOT IS_DIRECTORY "${PLUGINS_DIR}")
    message(FATAL_ERROR "PLUGINS_DIR '${PLUGINS_DIR}' is not a folder")
  endif()
  file(GLOB_RECURSE sources RELATIVE "${PLUGINS_DIR}"
    "${PLUGINS_DIR}/*.h" "${PLUGINS_DIR}/*.hpp" "${PLUGINS_DIR}/*.cpp" "${PLUGINS_DIR}/*.cc"
    "${PLUGINS_DIR}/*.inl")
  list(SORT sources)
  if(NOT sources)
    message(FATAL_ERROR "no sources under ${PLUGINS_DIR}: nothing was checked")
  endif()
  set(checked 0)
  foreach(relative ${sources})
    string(REGEX MATCH "^[^/]+" plugin "${relative}")
    if(plugin STREQUAL relative)
      list(APPEND offences "${relative}: a source outside any plugin folder")
      continue()
    endif()
    set(own_folder "${PLUGINS_DIR}/${plugin}")
    get_filename_component(file_dir "${PLUGINS_DIR}/${relative}" DIRECTORY)
    file(STRINGS "${PLUGINS_DIR}/${relative}" includes REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${includes})
      math(EXPR checked "${checked} + 1")
      if(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
        allowed_system_header("${CMAKE_MATCH_1}" ok)
        if(NOT ok)
          list(APPEND offences "${relative}: <${CMAKE_MATCH_1}> is neither <adit/...>, the standard library nor a Debian dependency")
        endif()
      elseif(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
        set(header "${CMAKE_MATCH_1}")
        get_filename_component(found "${file_dir}/${header}" ABSOLUTE)
        if(NOT EXISTS "${found}")
          get_filename_component(found "${own_folder}/${header}" ABSOLUTE)
        endif()
        string(FIND "${found}/" "${own_folder}/" at)
        if(NOT EXISTS "${found}" OR NOT at EQUAL 0)
          list(APPEND offences "${relative}: \"${header}\" is not a header of its own folder plugins/${plugin}")
        endif()
      else()
        string(STRIP "${line}" line)
        list(APPEND offences "${relative}: '${line}' names no header the check can verify")
      endif()
    endforeach()
  endforeach()
  list(LENGTH sources file_count)
  message(STATUS "${checked} includes in ${file_count} plugin files checked")
endif()

if(DEFINED COMPILE_COMMANDS)
  if(NOT DEFINED HOST_DIR)
    message(FATAL_ERROR "COMPILE_COMMANDS needs HOST_DIR, the host's source folder")
  endif()
  if(NOT EXISTS "${COMPILE_COMMANDS}")
    message(FATAL_ERROR "${COMPILE_COMMANDS} is missing (configure with CMAKE_EXPORT_COMPILE_COMMANDS ON)")
  endif()
  # CMake writes one "command": line per entry; the object (-o) says which
  # target folder the entry belongs to.
  file(STRINGS "${COMPILE_COMMANDS}" commands REGEX "^[ \t]*\"command\":")
  set(plugin_lines 0)
  string(REGEX REPLACE "([][+.*?^$()|\\\\])" "\\\\\\1" host_pattern "${HOST_DIR}")
  foreach(command ${commands})
    if(NOT command MATCHES " -o (plugins/[^ ]+)")
      continue()
    endif()
    set(object "${CMAKE_MATCH_1}")
    math(EXPR plugin_lines "${plugin_lines} + 1")
    if(command MATCHES " (-I|-isystem |-iquote )${host_pattern}(/[^ ]*)?( |$)")
      list(APPEND offences "${object}: compiled with the host's include folder ${HOST_DIR}${CMAKE_MATCH_2}")
    endif()
  endforeach()
  if(plugin_lines EQUAL 0)
    message(FATAL_ERROR "${COMPILE_COMMANDS} has no compile line of a plugin target: nothing was checked")
  endif()
  message(STATUS "${plugin_lines} compile lines of plugin targets checked")
endif()

if(NOT DEFINED PLUGINS_DIR AND NOT DEFINED COMPILE_COMMANDS)
  message(FATAL_ERROR "give PLUGINS_DIR, COMPILE_COMMANDS (with HOST_DIR) or both")
endif()

if(offences)
  list(LENGTH offences count)
  list(JOIN offences "\n  " text)
  message(FATAL_ERROR "plugins must depend on the SDK only; ${count} offence(s):\n  ${text}")
endif()
