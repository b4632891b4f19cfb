# ilc: linear and lifted models of the plant and error metrics. Eigen only.
add_library(hbird_ilc STATIC
  analytic_model.cc
  error_metrics.cc
  lifted_model.cc
  linear_model.cc
  markov_identification.cc
  robust_monotone.cc
  task_lifted_model.cc
)
target_link_libraries(hbird_ilc PUBLIC hbird_base Eigen3::Eigen)
target_compile_options(hbird_ilc PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::ilc (hbirdConfig.cmake), headers under include/hbird/ilc.
hbird_install_part(ilc HEADERS
  analytic_model.h
  error_metrics.h
  lifted_model.h
  linear_model.h
  markov_identification.h
  robust_monotone.h
  task_lifted_model.h
)
