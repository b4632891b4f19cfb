# `hbird fit` of the one value of Table 3's G-ILC the paper leaves open on a
# stand that could exist (the stand and loop of paper_table3_gilc.yaml, not
# fitted): eq. 35's zeta. The result is scenarios/paper_table3_gilc.yaml.
#   build/hbird fit scenarios/fit_table3_gilc.yaml -j 2
# Leave-one-out (trial 16 predicted from 1/3/6):
#   build/hbird fit scenarios/fit_table3_gilc.yaml --holdout-trials 16
name: fit_table3_gilc
description: Fits eq. 35's zeta of paper_table3_gilc (realistic stand, 4 rad/s loop) to Table 3 (G-ILC)
seed: 0
paper_table: 3
trials: 16

# The stand as a real one would be (docs/faithful.md): stand.preset
# realistic - CoM 2 cm above the ball, bearing friction and damping, IMU
# noise and bias, a hand-released start - each a key that can be switched
# off on its own (docs/explanation/stand.md gives the sources).
stand:
  preset: realistic

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler
  omega_max_rad_s: 838  # RotorS; Table 2's 200 is AscTec's command scale

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

# The attitude hold, not fitted: natural frequency 4 rad/s and damping ratio
# 0.7 about the pivot (I = 10.7e-3 + m h^2 = 10.92e-3 kg m^2), so
# kp = I wn^2 + m g h = 0.175 + 0.107 = 0.282 N m/rad (2.6 times the
# inverted pendulum's m g h) and kd = 2 zeta wn I = 0.0612 N m s/rad.
# Why 4 rad/s (docs/faithful.md): above sqrt(m g h / I) = 3.1 rad/s, where
# the stand falls away from level without the loop, and well below what the
# rotors allow (RotorS's motor time constants 12.5 / 25 ms put their corner
# at 40 rad/s; a loop a decade below keeps its phase margin).
feedback:
  enabled: true
  kp_nm_per_rad: [0.282, 0.282, 0.2]
  kd_nms_per_rad: [0.0612, 0.0612, 0.085]

# The experimenter's model: the nominal stand (CoM on the pivot, no
# friction), as the paper's; the true stand differs from it.
controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient-optimal
  settings: {zeta: 1.0, first_beta_relative: 0.1, first_trials: 1}

fit:
  parameters:
    # rad^6 / (N m)^4. The paper: "small", with no unit. Its scale here is
    # ||G G^T e_2||^2 = 1.06e3 (measured from the law's gain at trial 2 for
    # two zetas). First fitted over [1e-3, 1e3] (zeta at most that scale,
    # the strict reading of "small"): zeta ended at 1e-3, the low end, with
    # ratios 0.575 / 0.111 / 0.059 against 0.719 / 0.277 / 0.161 - under
    # that reading G-ILC on this stand is 2.5x too fast. This range lets
    # the data say what zeta would have to be (faithful.md: 2.3 times the
    # scale, not small); the start is in the basin the first fit missed.
    law.settings.zeta: {range: [1.0e-3, 1.0e7], log: true, start: 1.0e4}
  target: {table: table3-gilc, channel: pitch}
  optimiser: {algorithm: cobyla, max_evaluations: 12, seed: 1, starts: 2}

output:
  directory: runs/fit_table3_gilc
