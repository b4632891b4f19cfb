# `hbird fit` against the paper's Table 4 (the experiment, with the gust),
# NO-ILC with Q = 0.1 (the paper's) and Q_k = Q q_growth^(k-1): fits R (the
# paper gives none) and the growth of Q_k, on the stand as fitted for
# Table 4's G-ILC (scenarios/paper_table4_gilc.yaml: loop and gust scale).
# The result is scenarios/paper_table4_noilc.yaml.
#   build/hbird fit scenarios/fit_table4_noilc.yaml
name: fit_table4_noilc
description: Calibrates paper_table4_noilc against Table 4 (NO-ILC, with disturbance), on the Table 4 G-ILC stand
seed: 0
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
  settings: {q: 0.1, r: 2.5e4, q_growth: 1.1, solver: riccati}

disturbances:
  # The paper's injected torque, exp(-0.1 t) (sin t, cos t, 0) for 2..6 s,
  # repeating; scale as fitted for Table 4's G-ILC.
  - type: paper_gust
    scale_nm: 1.71193e-4
    frame: body
    repeating: true

fit:
  parameters:
    law.settings.r: {range: [1.0e2, 1.0e7], log: true, start: 2.5e4}   # 1/(N m)^2
    law.settings.q_growth: {range: [1.0, 3.0], start: 1.1}            # Q_{k+1} / Q_k
  target: {table: table4-noilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 25, seed: 1}

output:
  directory: runs/fit_table4_noilc
