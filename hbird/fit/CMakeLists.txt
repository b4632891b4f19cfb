# fit: scenario parameters fitted to a measured convergence curve (the
# paper's tables or a rig's trials) with NLopt's derivative-free optimisers.
add_library(hbird_fit STATIC
  fit_identifiability.cc
  fit_objective.cc
  fit_report.cc
  fit_runner.cc
  fit_slurm_script.cc
  fit_spec.cc
  fit_tasks.cc
  fit_target.cc
)
target_link_libraries(hbird_fit PUBLIC hbird_trial hbird_output Eigen3::Eigen
                      PRIVATE NLopt::nlopt)  # nlopt.hpp wraps the C library
target_compile_options(hbird_fit PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::fit (hbirdConfig.cmake), headers under include/hbird/fit.
hbird_install_part(fit HEADERS
  fit_identifiability.h
  fit_objective.h
  fit_runner.h
  fit_slurm_script.h
  fit_spec.h
  fit_tasks.h
  fit_target.h
)
