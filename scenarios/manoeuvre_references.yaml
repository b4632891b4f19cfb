# A manoeuvre built from the reference types other than the paper's sine:
# a tapered step on roll, a linear chirp on pitch and a minimum-jerk turn on
# yaw, learnt by norm-optimal ILC on the PD-stabilised stand. The tapers make
# value and slope continuous, so nothing asks for an impulse of torque.
name: manoeuvre_references
description: Tapered roll step, pitch chirp and minimum-jerk yaw turn, norm-optimal ILC, PD-stabilised stand
seed: 0
trials: 8

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  # 0.08 rad from 1 s to 8 s, raised-cosine ramps of 1 s at both ends.
  roll: {type: step, amplitude_rad: 0.08, start_s: 1.0, end_s: 8.0, taper_s: 1.0}
  # 0.05 rad, 0.1 Hz rising linearly to 0.5 Hz over 8 s, faded in and out.
  pitch:
    - {type: chirp, amplitude_rad: 0.05, f0_hz: 0.1, f1_hz: 0.5, sweep: linear,
       duration_s: 8.0, start_s: 1.0, end_s: 9.0, taper_s: 0.5}
  # A 0.05 rad turn over 3 s from t = 2 s, then back down from t = 6 s: a sum.
  yaw:
    - {type: minimum_jerk, from_rad: 0.0, to_rad: 0.05, duration_s: 3.0, start_s: 2.0}
    - {type: minimum_jerk, from_rad: 0.0, to_rad: -0.05, duration_s: 3.0, start_s: 6.0}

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
    q: [1.0, 1.0, 1.0]           # 1/rad^2
    r: [1.0e-4, 1.0e-4, 1.0e-4]  # 1/(N m)^2
    solver: riccati              # O(N)

output:
  directory: runs/manoeuvre_references
