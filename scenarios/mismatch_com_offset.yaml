# Model-mismatch sweep: the true CoM sits above (+z) or below (-z) the pivot
# while the controller believes it is on it. Above the pivot the stand is an
# inverted pendulum: a 0.7 mm probe already ruined open-loop ILC over a 10 s
# trial (issue 5). The grid shows where the open loop and the PD-stabilised
# loop each stop converging. 10 s trials as the paper's, 20 ms ILC sample.
# Run: hbird sweep scenarios/mismatch_com_offset.yaml
name: mismatch_com_offset
description: CoM offset from the pivot (z, -2..+2 mm) of the true plant, open vs PD-stabilised loop, norm-optimal
seed: 0
trials: 10

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.02
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

# r = 300: open_loop_noilc.yaml's weight, monotone on the open stand.
law:
  name: norm-optimal
  settings: {r: 300}

# The set `hbird robust` certifies (docs/robustness.md), on the sweep's 9
# values.
uncertainty:
  com_offset_z_m: [-0.002, 0.002]
  points: 9

sweep:
  grid:
    perturbation.com_offset_m: {linspace: [-0.002, 0.002, 9], format: "[0, 0, {}]"}
    feedback.enabled: [false, true]
  prediction:
    max_dense_size: 1000  # 3N = 1500 here: rho(E), ||E|| skipped, operator prediction kept

output:
  directory: runs/mismatch_com_offset
