# Run by CTest (see CMakeLists.txt here). Every step fails the test with a
# message saying which step and why.

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/example-build)

# 1. Install Adit as a third party would find it.
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("installing the build" ${CMAKE_COMMAND} --install ${ADIT_BUILD_DIR} --prefix ${prefix} ${config_args})

# 2. Configure and build the example out of tree, against the installation only.
run("configuring the example"
  ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build} -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("building the example" ${CMAKE_COMMAND} --build ${example_build})
set(plugin ${example_build}/plugins/griffith_criterion.so)
if(NOT EXISTS ${plugin})
  message(FATAL_ERROR "the example built, but ${plugin} is not there")
endif()

# 3. The installed program finds it through ADIT_PLUGIN_PATH, without rebuilding.
set(adit ${prefix}/bin/adit)
run("adit plugins --json"
  ${CMAKE_COMMAND} -E env ADIT_PLUGIN_PATH=${example_build}/plugins ${adit} plugins --json)
string(JSON library_count LENGTH "${run_output}" libraries)
set(found FALSE)
math(EXPR last "${library_count} - 1")
foreach(i RANGE ${last})
  string(JSON id GET "${run_output}" libraries ${i} id)
  if(id STREQUAL "example.griffith")
    string(JSON loaded GET "${run_output}" libraries ${i} loaded)
    string(JSON reason GET "${run_output}" libraries ${i} reason)
    if(NOT loaded)
      message(FATAL_ERROR "adit plugins lists example.griffith as refused: ${reason}")
    endif()
    set(found TRUE)
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "adit plugins does not list example.griffith:\n${run_output}")
endif()

# 4. The conformance battery passes it.
run("adit conformance" ${adit} conformance ${plugin})
if(NOT run_output MATCHES "([0-9]+) passed, 0 failed")
  message(FATAL_ERROR "adit conformance did not pass the example:\n${run_output}")
endif()
set(passed ${CMAKE_MATCH_1})
if(run_output MATCHES "no conformance battery for failure-criterion")
  message(FATAL_ERROR "adit conformance ran no failure-criterion battery:\n${run_output}")
endif()
message(STATUS "example.griffith: installed, built out of tree, loaded, ${passed} conformance checks passed")
