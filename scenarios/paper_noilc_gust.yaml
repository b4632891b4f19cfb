# Table 4's setting (Foudeh, Luk & Whidborne 2020): the Table 3 reference and
# loop of scenarios/paper_noilc.yaml, 10 trials, with the paper's wind gust.
name: paper_noilc_gust
description: Norm-optimal ILC, Table 3 setting with the paper's gust (Table 4 setting), PD-stabilised stand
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

# The paper's disturbance (section 5): torques exp(-0.1 t) (sin t, cos t, 0)
# on roll and pitch for 2 < t < 6 s, the same every trial. The paper gives
# no unit or scale: 0.005 N m is 1.1% of the 0.45 N m roll/pitch authority,
# and deflects the stabilised stand by about 0.02 rad (kp = 0.2 N m/rad).
disturbances:
  - type: paper_gust
    scale_nm: 0.005
    frame: body
    repeating: true

output:
  directory: runs/paper_noilc_gust
