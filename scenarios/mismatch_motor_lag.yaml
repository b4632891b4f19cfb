# Model-mismatch sweep: the true rotors lag (first order, time constant tau;
# RotorS uses 12.5 ms) while the controller's model has none. Lag adds a
# relative degree the controller does not know of.
# Run: hbird sweep scenarios/mismatch_motor_lag.yaml
name: mismatch_motor_lag
description: Unmodelled motor lag 0..100 ms on the true plant, gradient-optimal vs norm-optimal, PD-stabilised stand
seed: 0
trials: 12

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.02
  trial_length_s: 6.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 0.5, period_s: 5.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal

# The set `hbird robust` certifies (docs/robustness.md).
uncertainty:
  motor_time_constant_s: [0, 0.1]
  points: 21

sweep:
  grid:
    perturbation.motor_time_constant_s: [0, 0.005, 0.0125, 0.025, 0.05, 0.1]
    law:
      - {name: gradient-optimal, settings: {zeta: 1.0e-8}}
      - {name: norm-optimal, settings: {r: 1.0e-4}}

output:
  directory: runs/mismatch_motor_lag
