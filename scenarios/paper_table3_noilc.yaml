# The paper's Table 3, NO-ILC (its simulation, no disturbance), with the
# paper's own law and weight on a stand that could exist: norm-optimal ILC
# (eq. 48) with the paper's Q = 0.1, fixed (the paper states no schedule),
# and R, the one value it does not give, fitted by
# `hbird fit scenarios/fit_table3_noilc.yaml` (docs/explanation/faithful.md
# has the fit's report: R is determined, no value at a range end).
# hbird tuned for speed in the same setting is scenarios/paper_noilc.yaml.
#
# Reference: one period of a sine on roll and pitch from 1 s to 9 s; the sine
# is zero there, so the value is continuous and only its slope jumps (the
# paper's "non-smooth" Fig. 4). Amplitude 0.096 rad makes the trial-1 error
# 2-norm over 1000 samples 0.096 * sqrt(400) = 1.92, the paper's value.
name: paper_table3_noilc
description: Table 3 NO-ILC as the paper ran it (Q = 0.1 fixed, R fitted) on the realistic stand with a 4 rad/s attitude loop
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
  settings:
    q: 0.1          # 1/rad^2, the paper's Q
    r: 7.23394      # 1/(N m)^2, fitted (the paper gives none)
    q_growth: 1.0   # Q fixed, as the paper states it
    solver: riccati # Riccati, O(N); the dense solver agrees (tested)

output:
  directory: runs/paper_table3_noilc
