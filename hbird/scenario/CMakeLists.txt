# scenario: the settings structs and the scenario file (YAML) that fills them.
# scenario_schema.h is the one table of keys; the archives below visit it.
add_library(hbird_scenario STATIC
  disturbance_types.cc
  event_assignments_reader.cc
  identified_model_check.cc
  identified_model_file.cc
  key_location.cc
  law_settings_reader.cc
  plugin_list_reader.cc
  shipped_files.cc
  reference_keys.cc
  scenario_checks.cc
  scenario_emitter.cc
  scenario_events.cc
  scenario_file.cc
  scenario_keys.cc
  scenario_limits.cc
  scenario_overrides.cc
  scenario_reader.cc
  section_reader.cc
  stand_preset.cc
  yaml_context.cc
  yaml_document.cc
  yaml_scalars.cc
)
target_link_libraries(hbird_scenario PUBLIC hbird_base hbird_laws hbird_reference yaml-cpp
                      PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(hbird_scenario PRIVATE ${HBIRD_WARNINGS})
# shipped_files.cc: where hbird's models and scenarios are (installed,
# source tree).
target_compile_definitions(hbird_scenario PRIVATE
  HBIRD_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/hbird"
  HBIRD_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")

# Installed as hbird::scenario (hbirdConfig.cmake), headers under include/hbird/scenario.
hbird_install_part(scenario HEADERS
  disturbance_types.h
  field_rules.h
  identified_model_file.h
  shipped_files.h
  scenario.h
  scenario_emitter.h
  scenario_error.h
  scenario_events.h
  scenario_file.h
  section_reader.h
  scenario_keys.h
  scenario_overrides.h
  scenario_schema.h
  stand_preset.h
)
