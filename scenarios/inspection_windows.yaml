# Point-to-point ILC with windows (issue 19; docs/point-to-point.md): an
# inspection pass that must hold the camera on a line for two stretches,
# roll and pitch tracked over [2, 3] s and [6, 7.5] s (the second counting
# twice), yaw tracked throughout; free elsewhere. The stand and gust of
# scenarios/inspection_points.yaml.
name: inspection_windows
description: Point-to-point norm-optimal ILC over two windows (roll, pitch), yaw throughout, paper's gust repeating
seed: 0
trials: 8

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

# Inside a window the target is the reference.
reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

tracking:
  roll:
    windows: [{from_s: 2, to_s: 3}, {from_s: 6, to_s: 7.5, weight: 2}]
  pitch:
    windows: [{from_s: 2, to_s: 3}, {from_s: 6, to_s: 7.5, weight: 2}]
  yaw:
    windows: [{from_s: 0, to_s: 10}]

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings:
    solver: riccati
    r: 1.0e-6

disturbances:
  - type: paper_gust
    scale_nm: 0.005
    frame: body
    repeating: true

output:
  directory: runs/inspection_windows
