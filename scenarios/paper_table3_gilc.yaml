# The paper's Table 3, G-ILC (its simulation, no disturbance), with the
# paper's own law on a stand that could exist: gradient ILC with the optimal
# gain of eq. 35 after a fixed first step (assumption IV: "beta_old is
# heuristically selected for the first step"; the paper's beta = 0.1, read
# with the lifted G normalised to sigma_max(G) = 1), and eq. 35's zeta, the
# one value the paper leaves open ("small"), fitted by
# `hbird fit scenarios/fit_table3_gilc.yaml`.
#
# NOT within the 20% targets (a finding, docs/explanation/faithful.md): the
# best zeta leaves trial 3 31% fast and trials 6 / 16 18% / 26% slow, and
# zeta = 2.5e3 is 2.3 times ||G G^T e_2||^2, not "small"; with zeta small
# the law converges 2.5 times too fast. A 6 rad/s loop gives the same shape.
# hbird tuned for speed in the same setting is scenarios/paper_gilc.yaml.
#
# Reference: one period of a sine on roll and pitch from 1 s to 9 s; the sine
# is zero there, so the value is continuous and only its slope jumps (the
# paper's "non-smooth" Fig. 4). Amplitude 0.096 rad makes the trial-1 error
# 2-norm over 1000 samples 0.096 * sqrt(400) = 1.92, the paper's value.
name: paper_table3_gilc
description: Table 3 G-ILC as the paper ran it (eq. 35 after a fixed first step beta = 0.1 normalised, zeta fitted) on the realistic stand with a 4 rad/s attitude loop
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
  settings:
    # Weight on beta_k^2 in eq. 30 (rad^6 / (N m)^4; the paper: "small").
    zeta: 2458.24
    first_beta_relative: 0.1   # the paper's beta, G normalised (assumption IV)
    first_trials: 1

output:
  directory: runs/paper_table3_gilc
