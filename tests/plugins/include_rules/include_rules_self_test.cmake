# Shows check_plugin_includes.cmake can fail (cmake -P this file, with
# -DCHECKER=<script> -DWORK_DIR=<scratch folder>): a fixture tree of one good
# and one bad plugin, and a fixture compile database, each must be judged
# exactly as expected.
cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE "${WORK_DIR}")

function(write path)
  file(WRITE "${WORK_DIR}/${path}" "${ARGN}")
endfunction()

# A good plugin: SDK, standard, dependency and own-folder headers.
write(plugins/good/good.h "#pragma once\n#include <adit/visualizer.h>\n#include <vector>\n")
write(plugins/good/detail/part.h "#pragma once\n#include \"../good.h\"\n")
write(plugins/good/good.cpp "#include \"good.h\"\n#include \"detail/part.h\"\n\n#include <adit/viz/grid_sampler.h>\n#include <Eigen/Dense>\n#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>\n#include <cmath>\n  #  include <string_view>\n")
# A bad plugin: one offence per file.
write(plugins/bad/host_header.cpp "#include \"core/scalars/grid_sampler.h\"\n")
write(plugins/bad/other_plugin.cpp "#include \"../good/good.h\"\n")
write(plugins/bad/unlisted_library.cpp "#include <imgui.h>\n")
write(plugins/bad/posix_header.cpp "#include <dlfcn.h>\n")
write(plugins/bad/macro_include.cpp "#define HEADER <vector>\n#include HEADER\n")

function(run_checker result output)
  execute_process(COMMAND ${CMAKE_COMMAND} ${ARGN} -P "${CHECKER}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result} ${rc} PARENT_SCOPE)
  set(${output} "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_in text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected the checker to report '${what}'; it said:\n${text}")
  endif()
endfunction()

# 1. The bad plugin fails, each file named; the good one is not mentioned.
run_checker(rc out -DPLUGINS_DIR=${WORK_DIR}/plugins)
if(rc EQUAL 0)
  message(FATAL_ERROR "the checker passed a tree with bad includes:\n${out}")
endif()
expect_in("${out}" "5 offence(s)")
expect_in("${out}" "bad/host_header.cpp: \"core/scalars/grid_sampler.h\" is not a header of its own folder")
expect_in("${out}" "bad/other_plugin.cpp: \"../good/good.h\" is not a header of its own folder")
expect_in("${out}" "bad/unlisted_library.cpp: <imgui.h>")
expect_in("${out}" "bad/posix_header.cpp: <dlfcn.h>")
expect_in("${out}" "bad/macro_include.cpp: '#include HEADER'")
if(out MATCHES "(^|\n)[ \t]*good/")
  message(FATAL_ERROR "the checker refused a good plugin's include:\n${out}")
endif()

# 2. The good plugin alone passes.
file(REMOVE_RECURSE "${WORK_DIR}/plugins/bad")
run_checker(rc out -DPLUGINS_DIR=${WORK_DIR}/plugins)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the checker refused a good plugin:\n${out}")
endif()

# 3. A compile database: only the plugin target's host include is an offence.
set(host ${WORK_DIR}/src/host)
write(compile_commands.json "[
{
  \"directory\": \"${WORK_DIR}/build\",
  \"command\": \"/usr/bin/c++ -I${WORK_DIR}/src/sdk/include -I${host}/core/scalars/../.. -o plugins/bad/CMakeFiles/bad.dir/bad.cpp.o -c ${WORK_DIR}/src/plugins/bad/bad.cpp\",
  \"file\": \"${WORK_DIR}/src/plugins/bad/bad.cpp\"
},
{
  \"directory\": \"${WORK_DIR}/build\",
  \"command\": \"/usr/bin/c++ -I${WORK_DIR}/src/sdk/include -o plugins/good/CMakeFiles/good.dir/good.cpp.o -c ${WORK_DIR}/src/plugins/good/good.cpp\",
  \"file\": \"${WORK_DIR}/src/plugins/good/good.cpp\"
},
{
  \"directory\": \"${WORK_DIR}/build\",
  \"command\": \"/usr/bin/c++ -I${host} -o host/core/CMakeFiles/adit_core.dir/model.cpp.o -c ${host}/core/model.cpp\",
  \"file\": \"${host}/core/model.cpp\"
}
]
")
run_checker(rc out -DCOMPILE_COMMANDS=${WORK_DIR}/compile_commands.json -DHOST_DIR=${host})
if(rc EQUAL 0)
  message(FATAL_ERROR "the checker passed a plugin target compiled with the host's include folder:\n${out}")
endif()
expect_in("${out}" "1 offence(s)")
expect_in("${out}" "plugins/bad/CMakeFiles/bad.dir/bad.cpp.o: compiled with the host's include folder")
message(STATUS "the include checker refuses each kind of bad include and passes good ones")
