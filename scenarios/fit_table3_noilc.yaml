# `hbird fit` of what the paper's NO-ILC leaves open: R (the paper gives
# only Q = 0.1) and the growth of its iteration-varying Q_k (assumption IV),
# on the PD loop calibrated with G-ILC (scenarios/paper_table3_gilc.yaml).
# The result is scenarios/paper_table3_noilc.yaml.
#   build/hbird fit scenarios/fit_table3_noilc.yaml
name: fit_table3_noilc
description: Calibrates the unstated R and the Q_k schedule of paper_table3_noilc against Table 3 (NO-ILC), on the G-ILC loop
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
  kp_nm_per_rad: [0.00263251, 0.00263251, 0.2]
  kd_nms_per_rad: [0.001, 0.001, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings: {q: 0.1, r: 2.3e4, q_growth: 1.4, solver: riccati}

fit:
  parameters:
    law.settings.r: {range: [1.0e3, 1.0e6], log: true, start: 2.3e4}   # 1/(N m)^2
    law.settings.q_growth: {range: [1.0, 3.0], start: 1.4}            # Q_{k+1} / Q_k
  target: {table: table3-noilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 25, seed: 1}

output:
  directory: runs/fit_table3_noilc
