# base: what every part shares and nothing else: vectors and channel names,
# exit codes, atomic file writes, SHA-256, a progress bar, the version
# string.
configure_file(version.h.in ${HBIRD_GENERATED_DIR}/hbird/base/version.h @ONLY)
add_library(hbird_base STATIC
  atomic_file.cc
  csv_split.cc
  directory_lock.cc
  interrupt_watch.cc
  numeric_csv.cc
  private_workspace.cc
  progress_bar.cc
  sha256.cc
  shell_quote.cc
  text_file.cc
  utf8_text.cc
)
target_include_directories(hbird_base PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${HBIRD_GENERATED_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hbird_base PUBLIC fmt::fmt PRIVATE OpenSSL::Crypto)
target_compile_options(hbird_base PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::base (hbirdConfig.cmake), headers under include/hbird/base.
hbird_install_part(base HEADERS
  atomic_file.h
  channels.h
  csv_cell.h
  csv_split.h
  directory_lock.h
  error_kinds.h
  exit_code.h
  interrupt_watch.h
  json_number.h
  numeric_csv.h
  progress_bar.h
  round_off.h
  series_colours.h
  private_workspace.h
  sha256.h
  single_line.h
  shell_quote.h
  splitmix64.h
  text_file.h
  time_plot_frame.h
  utf8_text.h
  vec3.h
)
install(FILES ${HBIRD_GENERATED_DIR}/hbird/base/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hbird/base)
