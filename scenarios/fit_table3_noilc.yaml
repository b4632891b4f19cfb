# `hbird fit` of the one value of Table 3's NO-ILC the paper leaves open, on
# the stand and loop of paper_table3_gilc.yaml (not fitted): R. The paper
# gives Q = 0.1 and no R; only Q / R matters for constant weights (Q fixed,
# as the paper states it: no iteration-varying schedule is fitted). The
# result is scenarios/paper_table3_noilc.yaml.
#   build/hbird fit scenarios/fit_table3_noilc.yaml -j 2
# Leave-one-out (trial 16 predicted from 1/3/6):
#   build/hbird fit scenarios/fit_table3_noilc.yaml --holdout-trials 16
name: fit_table3_noilc
description: Fits R of paper_table3_noilc (Q = 0.1 fixed; realistic stand, 4 rad/s loop) to Table 3 (NO-ILC)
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
  name: norm-optimal
  settings: {q: 0.1, r: 10.0, q_growth: 1.0, solver: riccati}

fit:
  parameters:
    # 1/(N m)^2. On this loop sigma_max(G)^2 = 25 (rad / N m)^2, so
    # Q sigma_max^2 / R runs from 250 (the slowest-learnt mode of the top
    # singular value gone in one trial) to 2.5e-4 (no learning in 16
    # trials) over the range: every R that learns at all.
    law.settings.r: {range: [1.0e-2, 1.0e4], log: true}
  target: {table: table3-noilc, channel: pitch}
  optimiser: {algorithm: cobyla, max_evaluations: 14, seed: 1, starts: 2}

output:
  directory: runs/fit_table3_noilc
