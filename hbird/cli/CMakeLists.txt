# cli: the hbird subcommands as functions (tested without a process) and the
# executable that parses arguments and calls them.
add_library(hbird_commands STATIC
  command_errors.cc
  command_set.cc
  command_suggestions.cc
  commands.cc
  fit_command.cc
  identify_command.cc
  new_command.cc
  paper_report.cc
  render_command.cc
  report_command.cc
  rig_commands.cc
  robust_command.cc
  schema_command.cc
  sweep_commands.cc
)
target_link_libraries(hbird_commands PUBLIC hbird_sweep hbird_fit hbird_plots hbird_output
                      hbird_report hbird_matfile hbird_rig hbird_render
                      PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
target_compile_options(hbird_commands PRIVATE ${HBIRD_WARNINGS})

add_executable(hbird_cli hbird_main.cc)
set_target_properties(hbird_cli PROPERTIES OUTPUT_NAME hbird
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(hbird_cli PRIVATE hbird_commands CLI11::CLI11)
target_compile_options(hbird_cli PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::commands (hbirdConfig.cmake), headers under include/hbird/cli.
hbird_install_part(commands DIRECTORY cli HEADERS
  command_errors.h
  command_suggestions.h
  commands.h
  fit_command.h
  identify_command.h
  paper_report.h
  render_command.h
  report_command.h
  rig_commands.h
  robust_command.h
  schema_command.h
  sweep_commands.h
)
install(TARGETS hbird_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
