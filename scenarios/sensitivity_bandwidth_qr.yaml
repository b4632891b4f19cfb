# Sensitivity: how fast norm-optimal ILC converges depends on two numbers the
# paper does not give - the bandwidth of the loop the ILC acts on and the
# ratio of its weights Q/R - far more than on the law itself. This sweep
# maps the final error ratio ||e_10|| / ||e_1|| over both: the PD
# stabiliser's natural frequency w_n (kp = I w_n^2, kd = 2 zeta I w_n with
# zeta = 0.7 and I = 10.7e-3 kg m^2 roll/pitch; yaw keeps 0.2 / 0.085) and
# r at q = 1 (Q/R = 1/r, 1/rad^2 over 1/(N m)^2).
#
# 5 bandwidths x 7 weights = 35 campaigns of 10 trials of 6 s at 20 ms
# (N = 300): about half a minute on two cores.
#   build/hbird sweep scenarios/sensitivity_bandwidth_qr.yaml -j 2
# writes runs/sensitivity_bandwidth_qr_sweep/robustness.png (the heat map
# in docs/images/sensitivity_bandwidth_qr.png).
name: sensitivity_bandwidth_qr
description: NO-ILC final error ratio against loop natural frequency and Q/R, PD-stabilised stand
seed: 0
trials: 10

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.02
  trial_length_s: 6.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings: {q: 1.0, r: 1.0e-4, solver: riccati}

sweep:
  grid:
    # number: w_n in rad/s (the plot's x axis). Top: kp w_n = 6 rad/s needs
    # kp * 0.096 rad = 0.037 N m of the ILC's feedforward against the pull
    # to level, inside the roll authority.
    feedback:
      - {label: "w_n 0.5", number: 0.5, value: {enabled: true, kp_nm_per_rad: [0.002675, 0.002675, 0.2], kd_nms_per_rad: [0.00749, 0.00749, 0.085]}}
      - {label: "w_n 1", number: 1.0, value: {enabled: true, kp_nm_per_rad: [0.0107, 0.0107, 0.2], kd_nms_per_rad: [0.01498, 0.01498, 0.085]}}
      - {label: "w_n 2", number: 2.0, value: {enabled: true, kp_nm_per_rad: [0.0428, 0.0428, 0.2], kd_nms_per_rad: [0.02996, 0.02996, 0.085]}}
      - {label: "w_n 4.3", number: 4.3, value: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}}
      - {label: "w_n 6", number: 6.0, value: {enabled: true, kp_nm_per_rad: [0.3852, 0.3852, 0.2], kd_nms_per_rad: [0.08988, 0.08988, 0.085]}}
    law.settings.r: {logspace: [1.0e-4, 100, 7]}
  prediction:
    max_dense_size: 1   # below 3N: no dense rho(E), the map is measured

output:
  directory: runs/sensitivity_bandwidth_qr
