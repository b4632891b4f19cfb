# Point-to-point ILC for an inspection flight (issue 19; docs/point-to-point.md):
# the camera, fixed in the body axes, must point at four targets - an
# insulator, a clamp, a damper, a fault - at t = 2, 4, 6, 8 s; between them
# the attitude is free. The stand and loop of scenarios/paper_gilc_gust.yaml
# (nominal stand, PD-stabilised, the paper's gust repeating every trial),
# learnt by norm-optimal ILC on the weighted error (O(N) Riccati solver).
name: inspection_points
description: Point-to-point norm-optimal ILC, camera on four targets at 2, 4, 6, 8 s, paper's gust repeating
seed: 0
trials: 8

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

# The attitude that points the camera at each target, as waypoints through
# them (linear in between, level at both ends). Only the instants below are
# learnt; the reference between them is what the plots draw.
reference:
  roll:  {type: waypoints, times_s: [0, 2, 4, 6, 8, 10], values_rad: [0, 0.08, -0.06, 0.05, -0.04, 0]}
  pitch: {type: waypoints, times_s: [0, 2, 4, 6, 8, 10], values_rad: [0, -0.05, 0.07, 0.06, -0.08, 0]}
  yaw:   {type: waypoints, times_s: [0, 2, 4, 6, 8, 10], values_rad: [0, 0.1, -0.08, 0.12, 0.0, 0]}

# The targets: each instant's target_rad is the reference there
# (target_rad: reference, the default); a number would override it.
tracking:
  roll:
    points: [{t_s: 2}, {t_s: 4}, {t_s: 6}, {t_s: 8}]
  pitch:
    points: [{t_s: 2}, {t_s: 4}, {t_s: 6}, {t_s: 8}]
  yaw:
    points: [{t_s: 2}, {t_s: 4}, {t_s: 6}, {t_s: 8}]

# As scenarios/paper_gilc_gust.yaml.
feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

# A small R: the points are met as fast as the model allows (the minimum
# R-norm input that meets them, on the controller's own model).
law:
  name: norm-optimal
  settings:
    solver: riccati
    r: 1.0e-6

# The paper's gust (section 5), the same every trial (paper_gilc_gust.yaml).
disturbances:
  - type: paper_gust
    scale_nm: 0.005
    frame: body
    repeating: true

output:
  directory: runs/inspection_points
