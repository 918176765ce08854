# Fuzzing the importers. Always: replay every seed and every saved crash
# input (crashes/<target>/) through the fuzz targets built with the normal
# compiler. When clang++ with libFuzzer is found: a short libFuzzer run per
# target, built by run_fuzz.sh in a separate CMake tree (libfuzzer/).
foreach(target surface dxf)
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  set_target_properties(fuzz_replay_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(fuzz_replay_${target} PRIVATE adit_warnings)
endforeach()
target_link_libraries(fuzz_replay_surface PRIVATE adit_surface_formats)
target_link_libraries(fuzz_replay_dxf PRIVATE adit_dxf_formats)

foreach(target surface dxf)
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${target})
endforeach()

find_program(ADIT_FUZZ_CLANGXX NAMES clang++ clang++-14)
if(ADIT_FUZZ_CLANGXX)
  foreach(target surface dxf)
    add_test(NAME fuzz_run_${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${ADIT_FUZZ_CLANGXX}
                     ${PROJECT_BINARY_DIR}/fuzz ${target} 8)
    set_tests_properties(fuzz_run_${target} PROPERTIES LABELS fuzz TIMEOUT 600 RESOURCE_LOCK adit_fuzz_build)
  endforeach()
endif()

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
