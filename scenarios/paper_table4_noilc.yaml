# The paper's Table 4, NO-ILC (its experiment on the real stand, with the
# injected torque), with the paper's law: norm-optimal ILC with Q = 0.1 and
# an iteration-varying Q_k = Q q_growth^(k-1) (assumption IV). hbird tuned
# for speed in the same setting is scenarios/paper_noilc_gust.yaml.
#
# The stand (loop and torque scale) is the one fitted for Table 4's G-ILC
# (scenarios/paper_table4_gilc.yaml); R (the paper gives none) and the growth
# of Q_k were fitted with `hbird fit scenarios/fit_table4_noilc.yaml`
# (25 campaigns, both identifiable): R = 6.76e4 1/(N m)^2, close to the
# 2.5e4 of Table 3, and a gentle growth of 7% per trial.
name: paper_table4_noilc
description: Table 4 NO-ILC as the paper ran it (Q = 0.1, Q_k), R and Q_k's growth fitted to Table 4, the Table 4 G-ILC stand
seed: 0
paper_table: 4
trials: 10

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
  kp_nm_per_rad: [0.00350618, 0.00350618, 0.2]
  kd_nms_per_rad: [0.000500383, 0.000500383, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings: {q: 0.1, r: 67570.5, q_growth: 1.07218, solver: riccati}

disturbances:
  # The paper's injected torque, exp(-0.1 t) (sin t, cos t, 0) for 2..6 s,
  # repeating; scale as fitted for Table 4's G-ILC.
  - type: paper_gust
    scale_nm: 1.71193e-4
    frame: body
    repeating: true

output:
  directory: runs/paper_table4_noilc
