# One test executable per part, mirroring hbird/<part>/; ctest runs them all.
find_package(GTest REQUIRED)
include(GoogleTest)

# hbird_part_tests(PART SOURCES... LIBS libs...)
function(hbird_part_tests part)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target hbird_${part}_tests)
  add_executable(${target} ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    HBIRD_TEST_BINARY="$<TARGET_FILE:hbird_cli>"
    HBIRD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} hbird_cli)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endfunction()

hbird_part_tests(base SOURCES
  base/csv_split_test.cc
  base/directory_lock_test.cc
  base/json_number_test.cc
  base/plain_file_output_test.cc
  base/progress_bar_test.cc
  base/sha256_test.cc
  base/splitmix64_test.cc
  base/text_file_test.cc
  base/utf8_text_test.cc
  LIBS hbird_base nlohmann_json::nlohmann_json)
hbird_part_tests(ilc SOURCES
  ilc/error_metrics_test.cc
  ilc/lifted_model_test.cc
  ilc/linear_model_test.cc
  ilc/markov_identification_test.cc
  ilc/robust_monotone_test.cc
  LIBS hbird_ilc)
hbird_part_tests(laws SOURCES
  laws/constrained_law_test.cc
  laws/law_config_test.cc
  laws/learning_laws_test.cc
  laws/plugin_test.cc
  laws/point_to_point_test.cc
  laws/predicted_convergence_test.cc
  laws/rate_limit_test.cc
  laws/riccati_recursion_test.cc
  LIBS hbird_laws)
hbird_part_tests(reference SOURCES
  reference/reference_csv_test.cc
  reference/reference_test.cc
  reference/tracking_settings_test.cc
  LIBS hbird_reference)
hbird_part_tests(rig SOURCES
  rig/learning_state_test.cc
  rig/rig_files_test.cc
  LIBS hbird_rig)

# Law plugins as test fixtures: good ones in C++ (the adapter) and in C (the
# bare ABI, version 2 and version 1 from the frozen header), and broken ones.
function(hbird_test_plugin name source)
  add_library(${name} MODULE ${source})
  if(source MATCHES "\\.c$")
    # C: the header alone, no hbird library (as a plugin written in C).
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    set_target_properties(${name} PROPERTIES C_STANDARD 11
                          C_VISIBILITY_PRESET hidden)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  else()
    target_link_libraries(${name} PRIVATE hbird_laws)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
endfunction()
hbird_test_plugin(hbird_test_laws_plugin laws/plugins/test_laws_plugin.cc)
hbird_test_plugin(hbird_test_no_symbol_plugin laws/plugins/no_symbol_plugin.cc)
hbird_test_plugin(hbird_test_abi_mismatch_plugin laws/plugins/abi_mismatch_plugin.cc)
hbird_test_plugin(hbird_test_builtin_clash_plugin laws/plugins/builtin_clash_plugin.cc)
hbird_test_plugin(hbird_test_trial_counter_plugin laws/plugins/trial_counter_plugin.cc)
hbird_test_plugin(hbird_test_v1_plugin laws/plugins/v1_scale_plugin.c)
hbird_test_plugin(hbird_test_c_v2_plugin laws/plugins/c_v2_plugin.c)
hbird_test_plugin(hbird_test_bad_table_plugin laws/plugins/bad_table_plugin.c)
hbird_test_plugin(hbird_test_marker_plugin laws/plugins/marker_plugin.cc)
set(HBIRD_TEST_PLUGIN_DEFINITIONS
  HBIRD_TEST_LAWS_PLUGIN="$<TARGET_FILE:hbird_test_laws_plugin>"
  HBIRD_TEST_NO_SYMBOL_PLUGIN="$<TARGET_FILE:hbird_test_no_symbol_plugin>"
  HBIRD_TEST_ABI_MISMATCH_PLUGIN="$<TARGET_FILE:hbird_test_abi_mismatch_plugin>"
  HBIRD_TEST_BUILTIN_CLASH_PLUGIN="$<TARGET_FILE:hbird_test_builtin_clash_plugin>"
  HBIRD_TEST_TRIAL_COUNTER_PLUGIN="$<TARGET_FILE:hbird_test_trial_counter_plugin>"
  HBIRD_TEST_V1_PLUGIN="$<TARGET_FILE:hbird_test_v1_plugin>"
  HBIRD_TEST_C_V2_PLUGIN="$<TARGET_FILE:hbird_test_c_v2_plugin>"
  HBIRD_TEST_BAD_TABLE_PLUGIN="$<TARGET_FILE:hbird_test_bad_table_plugin>"
  HBIRD_TEST_MARKER_PLUGIN="$<TARGET_FILE:hbird_test_marker_plugin>")
set(HBIRD_TEST_PLUGINS hbird_test_laws_plugin hbird_test_no_symbol_plugin
    hbird_test_abi_mismatch_plugin hbird_test_builtin_clash_plugin
    hbird_test_trial_counter_plugin hbird_test_v1_plugin hbird_test_c_v2_plugin
    hbird_test_bad_table_plugin hbird_test_marker_plugin)
target_compile_definitions(hbird_laws_tests PRIVATE ${HBIRD_TEST_PLUGIN_DEFINITIONS})
add_dependencies(hbird_laws_tests ${HBIRD_TEST_PLUGINS})
hbird_part_tests(scenario SOURCES
  scenario/shipped_files_test.cc
  scenario/scenario_file_test.cc
  scenario/uncertainty_keys_test.cc
  scenario/identified_model_keys_test.cc
  scenario/rate_limit_keys_test.cc
  scenario/scenario_limits_test.cc
  scenario/scenario_schema_test.cc
  scenario/yaml_document_test.cc
  scenario/stand_preset_test.cc
  scenario/resolved_round_trip_test.cc
  scenario/tracking_keys_test.cc
  LIBS hbird_scenario)
hbird_part_tests(plant SOURCES
  plant/actuator_authority_test.cc
  plant/attitude_test.cc
  plant/mjcf_loader_test.cc
  plant/mujoco_messages_test.cc
  plant/model_geometry_test.cc
  plant/plant_linearisation_test.cc
  plant/plant_perturbation_test.cc
  plant/plant_test.cc
  plant/stand_imperfections_test.cc
  LIBS hbird_plant hbird_trial)
hbird_part_tests(disturbances SOURCES
  disturbances/disturbance_campaign_test.cc
  disturbances/disturbances_test.cc
  disturbances/stand_variation_test.cc
  LIBS hbird_disturbances hbird_trial)
hbird_part_tests(trial SOURCES
  trial/campaign_events_test.cc
  trial/campaign_constrained_test.cc
  trial/campaign_safety_test.cc
  trial/campaign_tracking_test.cc
  trial/feasibility_test.cc
  trial/lift_rows_test.cc
  trial/mujoco_warning_test.cc
  trial/paper_scenarios_test.cc
  trial/robust_region_test.cc
  LIBS hbird_trial)
hbird_part_tests(output SOURCES
  output/previous_results_test.cc
  output/run_writer_test.cc
  LIBS hbird_output)
hbird_part_tests(plots SOURCES
  plots/gnuplot_test.cc
  plots/robustness_plot_test.cc
  plots/run_plots_test.cc
  LIBS hbird_plots)
hbird_part_tests(report SOURCES
  report/ratio_chart_test.cc
  report/report_test.cc
  report/sweep_table_file_test.cc
  LIBS hbird_report)
hbird_part_tests(matfile SOURCES
  matfile/mat_file_test.cc
  matfile/mat_write_failure_test.cc
  LIBS hbird_matfile)
hbird_part_tests(sweep SOURCES
  sweep/sweep_limits_test.cc
  sweep/sweep_test.cc
  sweep/sweep_identified_test.cc
  LIBS hbird_sweep)

hbird_part_tests(fit SOURCES
  fit/fit_faithful_gate_test.cc
  fit/fit_joint_identifiability_test.cc
  fit/fit_test.cc
  fit/fit_validation_test.cc
  LIBS hbird_fit)
hbird_part_tests(render SOURCES
  render/render_test.cc
  render/video_frame_test.cc
  LIBS hbird_render)
hbird_part_tests(cli SOURCES
  cli/command_errors_test.cc
  cli/commands_test.cc
  cli/file_bounds_test.cc
  cli/fit_tasks_test.cc
  cli/hbird_cli_test.cc
  cli/identify_command_test.cc
  cli/new_command_test.cc
  cli/output_safety_test.cc
  cli/paper_report_test.cc
  cli/plugin_cli_test.cc
  cli/plugin_consent_test.cc
  cli/render_command_test.cc
  cli/report_command_test.cc
  cli/results_one_run_test.cc
  cli/rig_commands_test.cc
  cli/robust_command_test.cc
  cli/schema_command_test.cc
  cli/rig_learn_equals_run_test.cc
  cli/shipped_scenarios_test.cc
  cli/sweep_interrupt_test.cc
  cli/render_progress_test.cc
  cli/error_messages_test.cc
  LIBS hbird_commands)
target_compile_definitions(hbird_cli_tests PRIVATE ${HBIRD_TEST_PLUGIN_DEFINITIONS})
add_dependencies(hbird_cli_tests ${HBIRD_TEST_PLUGINS})

# Canaries for the instrumented tree (scripts/test_sanitizers.sh): each
# commits one error and passes only if its sanitizer reports it, so a tree
# whose instrumentation went missing fails instead of passing everything.
if(HBIRD_SANITIZE OR HBIRD_FUZZ)
  add_executable(hbird_sanitizer_canary sanitizers/sanitizer_canary.cc)
  foreach(canary "heap-overflow;AddressSanitizer: heap-buffer-overflow"
                 "signed-overflow;runtime error: signed integer overflow"
                 "leak;LeakSanitizer: detected memory leaks")
    list(GET canary 0 error)
    list(GET canary 1 report)
    add_test(NAME sanitizer_canary_${error}
             COMMAND hbird_sanitizer_canary ${error})
    set_tests_properties(sanitizer_canary_${error} PROPERTIES
      PASS_REGULAR_EXPRESSION "${report}" LABELS sanitizer_canary)
  endforeach()
endif()

# The installed package, from a relocated prefix: an out-of-tree plugin
# (examples/custom_law) built against it and run by the installed hbird.
add_test(NAME install_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
                 ${PROJECT_BINARY_DIR})
set_tests_properties(install_package PROPERTIES TIMEOUT 300 LABELS install)
# Every installed header compiles alone against the installed prefix.
add_test(NAME install_headers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/headers_test.sh
                 ${PROJECT_BINARY_DIR})
set_tests_properties(install_headers PROPERTIES TIMEOUT 1200 LABELS install
                     PROCESSORS 2)

# The Python module (pytest from Debian, run by Debian's python3) and its
# example script.
if(HBIRD_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${HBIRD_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example
           COMMAND ${HBIRD_PYTHON_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/examples/python/convergence.py
                   --set trials=4 --set timing.trial_length_s=2
                   --out ${CMAKE_CURRENT_BINARY_DIR}/convergence_python.png)
  # pip install . into a fresh venv (the suite's build tree reused).
  add_test(NAME python_pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${HBIRD_PYTHON_EXECUTABLE})
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 300 LABELS install)
  # The walkthrough (examples/python/walkthrough.py), short: 4 trials.
  add_test(NAME python_walkthrough
           COMMAND ${HBIRD_PYTHON_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/examples/python/walkthrough.py
                   --trials 4 --out ${CMAKE_CURRENT_BINARY_DIR}/walkthrough)
  set_tests_properties(python_module python_example python_walkthrough PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HBIRD_SOURCE_DIR=${PROJECT_SOURCE_DIR};HBIRD_BINARY=$<TARGET_FILE:hbird_cli>;HBIRD_TEST_MARKER_PLUGIN=$<TARGET_FILE:hbird_test_marker_plugin>;MPLBACKEND=Agg"
    TIMEOUT 300)
endif()

# report.html in headless Chromium (label browser): a run with a video and a
# sweep, each page loaded from disk. Its own executable so the label marks
# only these tests.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_executable(hbird_report_browser_tests report/report_browser_test.cc)
target_include_directories(hbird_report_browser_tests PRIVATE
                           ${PROJECT_SOURCE_DIR})
target_link_libraries(hbird_report_browser_tests PRIVATE
                      nlohmann_json::nlohmann_json PkgConfig::LIBPNG
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(hbird_report_browser_tests PRIVATE
  HBIRD_TEST_BINARY="$<TARGET_FILE:hbird_cli>"
  HBIRD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hbird_report_browser_tests hbird_cli)
gtest_discover_tests(hbird_report_browser_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS browser)

# The shipped Slurm job script (scripts/slurm/) on a one-node cluster the test
# starts and stops itself, with a cancelled and resubmitted task. Root only;
# skipped (77) without slurm-wlm and munge, except under CI=true where that
# fails. Label slurm: scripts/test_sanitizers.sh leaves it out. It runs two
# shards at once, hence PROCESSORS 2.
add_test(NAME slurm_sweep_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh
                 $<TARGET_FILE:hbird_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_sweep_array PROPERTIES
                     LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600
                     PROCESSORS 2)

# The scripts `hbird fit --emit-slurm` writes, run by hand as the array's
# tasks (no cluster): merged, fit.json byte-identical to `hbird fit -j 1`.
# Label slurm: about job scripts, left out of the sanitizer run like the one
# above.
add_test(NAME fit_tasks_by_hand
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/fit_tasks_by_hand_test.sh
                 $<TARGET_FILE:hbird_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(fit_tasks_by_hand PROPERTIES LABELS slurm TIMEOUT 120)
