# libFuzzer targets (HBIRD_FUZZ=ON, clang; scripts/fuzz.sh builds and runs
# them). Not part of ctest: a fuzzer runs for a time, not to a verdict.
add_executable(hbird_scenario_fuzzer scenario_fuzzer.cc)
set_target_properties(hbird_scenario_fuzzer PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(hbird_scenario_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hbird_scenario_fuzzer PRIVATE hbird_scenario)
target_compile_definitions(hbird_scenario_fuzzer PRIVATE
  HBIRD_FUZZ_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_compile_options(hbird_scenario_fuzzer PRIVATE ${HBIRD_WARNINGS})
target_link_options(hbird_scenario_fuzzer PRIVATE -fsanitize=fuzzer)

# Rig logs, input files and learning states (hbird/rig).
add_executable(hbird_rig_fuzzer rig_fuzzer.cc)
set_target_properties(hbird_rig_fuzzer PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(hbird_rig_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hbird_rig_fuzzer PRIVATE hbird_rig)
target_compile_options(hbird_rig_fuzzer PRIVATE ${HBIRD_WARNINGS})
target_link_options(hbird_rig_fuzzer PRIVATE -fsanitize=fuzzer)
