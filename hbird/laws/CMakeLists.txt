# laws: the learning-law interface, its settings, the registry, every
# built-in law, the predicted convergence of a law on a plant, and law
# plugins (a C ABI, a header-only C++ adapter, the dlopen loader). Eigen only
# (plus the C library's dlopen).
add_library(hbird_laws STATIC
  box_constrained_riccati.cc
  constrained_norm_optimal_law.cc
  d_type_law.cc
  difference_penalty_riccati.cc
  error_feedback_law.cc
  gradient_law.cc
  gradient_optimal_law.cc
  law_config.cc
  law_registry.cc
  norm_optimal_law.cc
  norm_optimal_riccati.cc
  p_type_law.cc
  pd_type_law.cc
  plugin_law.cc
  plugin_loader.cc
  predicted_convergence.cc
  rate_limited_admm.cc
  riccati_recursion.cc
  simulated_prediction.cc
  shared_library.cc
)
target_link_libraries(hbird_laws PUBLIC hbird_ilc PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(hbird_laws PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::laws (hbirdConfig.cmake), headers under include/hbird/laws.
hbird_install_part(laws HEADERS
  box_constrained_riccati.h
  constrained_norm_optimal_law.h
  d_type_law.h
  difference_penalty_riccati.h
  error_feedback_law.h
  gradient_law.h
  gradient_optimal_law.h
  law_config.h
  law_description.h
  law_registry.h
  learning_law.h
  norm_optimal_law.h
  norm_optimal_riccati.h
  p_type_law.h
  pd_type_law.h
  plugin_abi.h
  plugin_adapter.h
  plugin_consent.h
  plugin_law.h
  plugin_loader.h
  predicted_convergence.h
  rate_limited_admm.h
  riccati_recursion.h
  simulated_prediction.h
  shared_library.h
)
