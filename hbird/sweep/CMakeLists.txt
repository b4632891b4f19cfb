# sweep: many campaigns over perturbed plants, in parallel and in shards,
# each measured against the convergence theory predicts.
add_library(hbird_sweep STATIC
  case_files.cc
  shard.cc
  sweep_merge.cc
  sweep_runner.cc
  sweep_spec.cc
)
target_link_libraries(hbird_sweep PUBLIC hbird_trial hbird_plots hbird_report
                      Threads::Threads)
target_compile_options(hbird_sweep PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::sweep (hbirdConfig.cmake), headers under include/hbird/sweep.
hbird_install_part(sweep HEADERS
  shard.h
  sweep_runner.h
  sweep_spec.h
)
