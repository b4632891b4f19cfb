# Model-mismatch sweep: how wrong may the controller's roll/pitch inertia be
# before learning stops working? The true plant's Ixx and Iyy are scaled by
# 0.25..4 (Izz kept); the controller keeps the paper's Table 2 model.
# Run: hbird sweep scenarios/mismatch_inertia.yaml
#
# Shorter than the paper's Table 3 setting (6 s trials at a 20 ms ILC
# sample, N = 300 per channel, 12 trials) so the 34 campaigns and the dense
# error maps (3N = 900, see sweep.prediction) fit in minutes on 2 cores.
name: mismatch_inertia
description: Roll/pitch inertia of the true plant scaled 0.25..4, gradient-optimal vs norm-optimal, PD-stabilised stand
seed: 0
trials: 12

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.02
  trial_length_s: 6.0

# One period of a sine, switched on at 0.5 s (non-smooth, as the paper's).
reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  yaw:   {type: zero}

# The paper scenarios' stabiliser (paper_gilc.yaml).
feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal

# The set `hbird robust` certifies (docs/robustness.md): the sweep's range,
# on the sweep's own 17 log-spaced values.
uncertainty:
  inertia_scale_roll_pitch: [0.25, 4]
  points: 17

sweep:
  grid:
    perturbation.inertia_scale: {logspace: [0.25, 4, 17], format: "[{}, {}, 1]"}
    law:
      - {name: gradient-optimal, settings: {zeta: 1.0e-8}}
      - {name: norm-optimal, settings: {r: 1.0e-4}}
  prediction:
    max_dense_size: 1200

output:
  directory: runs/mismatch_inertia
