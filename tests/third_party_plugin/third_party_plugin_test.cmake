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

# 5. A solve that uses it. `adit solve` writes strength factors once the
# model assigns a criterion (issue 6); until its help says so, this step
# only reports that it was skipped.
run("adit solve --help" ${adit} solve --help)
if(NOT run_output MATCHES "strength_factor")
  message(STATUS "adit solve does not write strength factors yet: solve step skipped")
  return()
endif()
set(model ${WORK_DIR}/griffith.adit)
file(WRITE ${model} "{
  \"format\": \"adit-model\", \"version\": 1,
  \"units\": {\"length\": \"m\", \"stress\": \"MPa\"},
  \"material\": {\"E\": 50000.0, \"nu\": 0.25,
    \"criterion\": {\"plugin\": \"example.failure_criterion.griffith\", \"parameters\": {\"tensile_strength\": 4.0}}},
  \"field_stress\": {\"sxx\": 30, \"syy\": 20, \"szz\": 15, \"sxy\": 0, \"syz\": 0, \"szx\": 0},
  \"excavations\": [{\"name\": \"sphere\", \"surface\": \"${ASSETS_DIR}/surfaces/icosphere_1.obj\"}],
  \"grids\": [{\"name\": \"box\", \"origin\": [-3, -3, -3], \"size\": [6, 6, 6], \"cells\": [4, 4, 4]}],
  \"analysis\": {\"strength_factor\": \"shear_ratio\"}
}
")
run("adit solve with the Griffith criterion"
  ${CMAKE_COMMAND} -E env ADIT_PLUGIN_PATH=${example_build}/plugins
  ${adit} solve ${model} --out ${WORK_DIR}/results)
foreach(result walls.vtu box.vti)
  file(READ ${WORK_DIR}/results/${result} contents)
  if(NOT contents MATCHES "strength_factor")
    message(FATAL_ERROR "adit solve wrote no strength_factor field to ${result}")
  endif()
endforeach()
message(STATUS "adit solve wrote strength factors with the Griffith criterion")
