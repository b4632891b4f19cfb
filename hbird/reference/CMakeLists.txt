# reference: r(t) per channel (sums of step, sine, chirp, minimum-jerk,
# waypoint and CSV terms), sampled on the ILC grid. Eigen only, so the
# scenario part can hold its settings.
add_library(hbird_reference STATIC
  reference.cc
  reference_csv.cc
  reference_settings.cc
  tracking_settings.cc
)
target_link_libraries(hbird_reference PUBLIC hbird_base Eigen3::Eigen)
target_compile_options(hbird_reference PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::reference (hbirdConfig.cmake), headers under include/hbird/reference.
hbird_install_part(reference HEADERS
  reference.h
  reference_csv.h
  reference_settings.h
  tracking_settings.h
)
