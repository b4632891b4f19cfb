# The paper's Table 3, NO-ILC (simulation, no disturbance), with the paper's
# own law and weight - hbird tuned for speed in the same setting is
# scenarios/paper_noilc.yaml.
#
# Law as the paper ran it: norm-optimal ILC (eq. 11) with Q = 0.1, the
# paper's value, and its assumption IV, an iteration-varying weight Q_k:
# here Q_k = 0.1 * q_growth^(k-1). The paper gives no R; R and the growth of
# Q_k were calibrated against Table 3 with `hbird fit`
# (scenarios/fit_table3_noilc.yaml, 25 campaigns: residuals -6.8%, +3.6%, -1.0%). A fixed weight cannot
# give Table 3's curve: its error norms are log-convex (the per-trial ratio
# never falls), while the paper's falls from 0.80 (trials 1-3) to 0.73
# (3-6).
#
# Loop: the one calibrated for G-ILC (scenarios/paper_table3_gilc.yaml), so
# the two laws run on the same stand: natural frequency 0.50 rad/s, damping
# ratio 0.23.
#
# Reference: as Table 3's G-ILC (trial-1 error 1.92, the paper's).
name: paper_table3_noilc
description: Table 3 NO-ILC as the paper ran it (Q = 0.1, iteration-varying Q_k), R and Q_k's growth calibrated, the G-ILC loop
seed: 0
paper_table: 3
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

# Calibrated with G-ILC (paper_table3_gilc.yaml).
feedback:
  enabled: true
  kp_nm_per_rad: [0.00263251, 0.00263251, 0.2]
  kd_nms_per_rad: [0.001, 0.001, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings:
    q: 0.1             # 1/rad^2, the paper's Q
    r: 25338.7         # 1/(N m)^2, fitted (the paper gives none)
    q_growth: 1.40546  # Q_{k+1} / Q_k, fitted (assumption IV)
    solver: riccati          # Riccati, O(N); the dense solver agrees (tested)

output:
  directory: runs/paper_table3_noilc
