# output: a run directory: what a campaign writes (summary.json, CSV, the
# resolved scenario, provenance) and how it is read back.
add_library(hbird_output STATIC
  paper_tables.cc
  previous_results.cc
  run_directory.cc
  run_session.cc
  run_writer.cc
  trial_csv_columns.cc
)
target_link_libraries(hbird_output PUBLIC hbird_trial nlohmann_json::nlohmann_json)
target_compile_options(hbird_output PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::output (hbirdConfig.cmake), headers under include/hbird/output.
hbird_install_part(output HEADERS
  paper_tables.h
  run_directory.h
  run_session.h
  run_writer.h
)
