# Norm-optimal ILC on the stabilised stand (the loop and reference of
# scenarios/paper_noilc.yaml) with a discrete "1-cosine" gust (MATLAB's
# Discrete Wind Gust Model, JSBSim's cosine gust profile): wind along y
# rising to 6 m/s over 1 s from t = 3 s, holding 2 s, falling over 1 s. It
# repeats every trial, so ILC learns to cancel it.
name: one_minus_cosine_gust
description: Norm-optimal ILC with a discrete 1-cosine side gust, the same every trial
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

# Natural frequency sqrt(kp / I) = 4.3 rad/s, damping ratio 0.7. kp is kept
# low because the stabiliser pulls toward level: the ILC input must supply
# kp * r = 0.02 N m, well inside the 0.45 N m roll authority about hover.
feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

# The paper's own model: eqs. 54-57 linearised, Table 2 values, discretised
# exactly (zero-order hold) with the stabiliser closed around it.
controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings:
    q: [1.0, 1.0, 1.0]        # 1/rad^2
    r: [1.0e-4, 1.0e-4, 1.0e-4]  # 1/(N m)^2
    # 1: the O(N) Riccati solver, exact to round-off (tested against the
    # dense one, solver 0) and about a thousand times faster to set up.
    solver: 1

disturbances:
  - type: one_minus_cosine
    peak_wind_mps: [0.0, 6.0, 0.0]
    start_s: 3.0
    ramp_s: 1.0
    hold_s: 2.0

output:
  directory: runs/one_minus_cosine_gust
