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
set(viz_example_build ${WORK_DIR}/viz-example-build)

# 1. Install Adit as a third party would find it.
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
run("installing the build" ${CMAKE_COMMAND} --install ${ADIT_BUILD_DIR} --prefix ${prefix} ${config_args})

# 2. Configure and build the examples out of tree, against the installation
# only: a criterion on Adit::sdk and a visualizer on the support library
# Adit::viz.
foreach(example criterion viz)
  if(example STREQUAL "criterion")
    set(source ${EXAMPLE_DIR})
    set(build ${example_build})
  else()
    set(source ${VIZ_EXAMPLE_DIR})
    set(build ${viz_example_build})
  endif()
  run("configuring the ${example} example"
    ${CMAKE_COMMAND} -S ${source} -B ${build} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}" "-DCMAKE_SHARED_LINKER_FLAGS=${EXAMPLE_FLAGS}")
  run("building the ${example} example" ${CMAKE_COMMAND} --build ${build})
endforeach()
set(plugin ${example_build}/plugins/griffith_criterion.so)
set(viz_plugin ${viz_example_build}/plugins/grid_layer_visualizer.so)
foreach(built ${plugin} ${viz_plugin})
  if(NOT EXISTS ${built})
    message(FATAL_ERROR "the example built, but ${built} is not there")
  endif()
endforeach()
set(plugin_path "${example_build}/plugins:${viz_example_build}/plugins")

# 3. The installed program finds it through ADIT_PLUGIN_PATH, without rebuilding.
set(adit ${prefix}/bin/adit)
run("adit plugins --json"
  ${CMAKE_COMMAND} -E env ADIT_PLUGIN_PATH=${plugin_path} ${adit} plugins --json)
string(JSON library_count LENGTH "${run_output}" libraries)
math(EXPR last "${library_count} - 1")
foreach(wanted example.griffith example.grid_layer)
  set(found FALSE)
  foreach(i RANGE ${last})
    string(JSON id GET "${run_output}" libraries ${i} id)
    if(id STREQUAL wanted)
      string(JSON loaded GET "${run_output}" libraries ${i} loaded)
      string(JSON reason GET "${run_output}" libraries ${i} reason)
      if(NOT loaded)
        message(FATAL_ERROR "adit plugins lists ${wanted} as refused: ${reason}")
      endif()
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "adit plugins does not list ${wanted}:\n${run_output}")
  endif()
endforeach()

# 4. The conformance battery passes both, each with its kind's battery.
foreach(pair "${plugin}|failure-criterion" "${viz_plugin}|visualizer")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 built)
  list(GET pair 1 kind)
  run("adit conformance ${built}" ${adit} conformance ${built})
  if(NOT run_output MATCHES "([0-9]+) passed, 0 failed")
    message(FATAL_ERROR "adit conformance did not pass ${built}:\n${run_output}")
  endif()
  set(passed ${CMAKE_MATCH_1})
  if(run_output MATCHES "no conformance battery for ${kind}")
    message(FATAL_ERROR "adit conformance ran no ${kind} battery:\n${run_output}")
  endif()
  message(STATUS "${built}: installed, built out of tree, loaded, ${passed} conformance checks passed")
endforeach()

# 5. A solve that uses the criterion. `adit solve` writes strength factors
# when the model assigns a criterion; a help text that no longer says so is
# a failure, not a reason to skip the step.
run("adit solve --help" ${adit} solve --help)
if(NOT run_output MATCHES "strength_factor")
  message(FATAL_ERROR "adit solve --help no longer mentions strength_factor; this test expects `adit solve` "
                      "to write strength factors:\n${run_output}")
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
  ${CMAKE_COMMAND} -E env ADIT_PLUGIN_PATH=${plugin_path}
  ${adit} solve ${model} --out ${WORK_DIR}/results)
foreach(result walls.vtu box.vti)
  file(READ ${WORK_DIR}/results/${result} contents)
  if(NOT contents MATCHES "strength_factor")
    message(FATAL_ERROR "adit solve wrote no strength_factor field to ${result}")
  endif()
endforeach()
message(STATUS "adit solve wrote strength factors with the Griffith criterion")

# 6. The visualizer on those results. The top layer of the 5 x 5 x 5 point
# grid (z = 3 m) lies wholly in rock, 2 m or more above the unit sphere:
# 4 x 4 cells, two triangles each, none left out. There sigma1 is the field's
# 30 MPa (sxx) disturbed by the opening by a few percent: a spherical
# opening's disturbance falls off as (a/r)^3 = 1/27 at r = 3 a (Goodier
# 1933), so every value must lie within 10% of 30 MPa.
run("adit viz with the grid-layer visualizer"
  ${CMAKE_COMMAND} -E env ADIT_PLUGIN_PATH=${plugin_path}
  ${adit} viz example.visualizer.grid_layer --input ${WORK_DIR}/results/box.vti
  --param layer=4 --param mode=smooth --param field=sigma1 -o ${WORK_DIR}/layer.vtp)
if(NOT run_output MATCHES "example\\.visualizer\\.grid_layer: ([0-9]+) triangles, 0 line segments, 0 glyphs of sigma1 \\[([-0-9.e+]+), ([-0-9.e+]+)\\]( MPa)?;")
  message(FATAL_ERROR "adit viz example.visualizer.grid_layer printed no summary of sigma1 triangles:\n${run_output}")
endif()
set(triangles ${CMAKE_MATCH_1})
set(low ${CMAKE_MATCH_2})
set(high ${CMAKE_MATCH_3})
if(NOT triangles EQUAL 32)
  message(FATAL_ERROR "the grid-layer visualizer built ${triangles} triangles on the top layer, not 4 x 4 x 2 = 32")
endif()
if(low LESS 27 OR high GREATER 33)
  message(FATAL_ERROR "sigma1 on the top layer spans [${low}, ${high}] MPa, not within 10% of the field's 30 MPa")
endif()
file(READ ${WORK_DIR}/layer.vtp vtp)
if(NOT vtp MATCHES "NumberOfPolys=\"32\"")
  message(FATAL_ERROR "${WORK_DIR}/layer.vtp does not hold the 32 triangles adit viz reported")
endif()
message(STATUS "example.grid_layer: built on Adit::viz, ran through adit viz: 32 triangles, sigma1 in [${low}, ${high}] MPa")
