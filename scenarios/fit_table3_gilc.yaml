# `hbird fit` of the loop the paper does not give: the PD stabiliser's
# stiffness and damping (roll and pitch), and eq. 35's zeta, that make the paper's own G-ILC
# (eq. 35 after a fixed first step beta = 0.1, G normalised) reproduce
# Table 3's ratios. The result is scenarios/paper_table3_gilc.yaml.
#   build/hbird fit scenarios/fit_table3_gilc.yaml
# The starts are the result of a first fit from mid-range (40 campaigns:
# kp 2.66e-3, kd 2.41e-3, residuals -10%, +9%, -19.5%); this one refines it.
name: fit_table3_gilc
description: Calibrates the PD loop of paper_table3_gilc against Table 3 (G-ILC)
seed: 0
trials: 16

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.005, 0.005, 0.2]
  kd_nms_per_rad: [0.03, 0.03, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient-optimal
  settings: {zeta: 1.0e-8, first_beta_relative: 0.1, first_trials: 1}

fit:
  parameters:
    # N m/rad and N m s/rad; yaw keeps the shipped gains (its reference is 0).
    feedback.kp_nm_per_rad: {range: [0.0005, 0.2], log: true, start: 0.00265557, format: "[{}, {}, 0.2]"}
    feedback.kd_nms_per_rad: {range: [0.001, 0.3], log: true, start: 0.00241453, format: "[{}, {}, 0.085]"}
    # eq. 35's zeta (the paper: "small", no value), rad^6 / (N m)^4: once
    # ||G G^T e||^2 falls to its size it shortens the steps.
    law.settings.zeta: {range: [1.0e-4, 1.0e8], log: true}
  target: {table: table3-gilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 60, seed: 1}

output:
  directory: runs/fit_table3_gilc
