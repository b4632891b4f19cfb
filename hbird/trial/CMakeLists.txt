# trial: one trial on the plant (the runner and its record) and a campaign of
# trials with the law updating the input between them.
add_library(hbird_trial STATIC
  campaign.cc
  campaign_setup.cc
  feasibility.cc
  preparation_checks.cc
  robust_region.cc
  lift_rows.cc
  mujoco_warnings.cc
  tracking_task.cc
  trial_runner.cc
)
target_link_libraries(hbird_trial PUBLIC hbird_plant hbird_disturbances
                      hbird_reference hbird_laws)
target_compile_options(hbird_trial PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::trial (hbirdConfig.cmake), headers under include/hbird/trial.
hbird_install_part(trial HEADERS
  campaign.h
  campaign_setup.h
  feasibility.h
  lift_rows.h
  mujoco_warnings.h
  robust_region.h
  campaign_result.h
  trial_metrics.h
  trial_record.h
  trial_runner.h
  tracking_task.h
)
