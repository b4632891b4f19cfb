# scenario: the settings structs and the scenario file (YAML) that fills them.
# scenario_schema.h is the one table of keys; the archives below visit it.
add_library(hbird_scenario STATIC
  disturbance_types.cc
  event_assignments_reader.cc
  reference_keys.cc
  scenario_checks.cc
  scenario_emitter.cc
  scenario_events.cc
  scenario_file.cc
  scenario_keys.cc
  scenario_limits.cc
  scenario_overrides.cc
  scenario_reader.cc
  stand_preset.cc
  yaml_context.cc
  yaml_document.cc
  yaml_scalars.cc
)
target_link_libraries(hbird_scenario PUBLIC hbird_base hbird_laws hbird_reference yaml-cpp)
target_compile_options(hbird_scenario PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::scenario (hbirdConfig.cmake), headers under include/hbird/scenario.
hbird_install_part(scenario HEADERS
  disturbance_types.h
  field_rules.h
  scenario.h
  scenario_emitter.h
  scenario_error.h
  scenario_events.h
  scenario_file.h
  scenario_keys.h
  scenario_overrides.h
  scenario_schema.h
  stand_preset.h
)
