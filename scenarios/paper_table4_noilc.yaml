# The paper's Table 4, NO-ILC (its experiment, with the injected torque),
# with the paper's law and weight on a stand that could exist (the stand,
# loop and injected torque of paper_table4_gilc.yaml): norm-optimal ILC with
# the paper's Q = 0.1, fixed, and R fitted by
# `hbird fit scenarios/fit_table4_noilc.yaml` (10.4; Table 3's fit gives
# 7.23, with which the pitch ratio at trial 7 is 36% low). Table 4's second
# column, printed e_psi, is read as roll (docs/explanation/faithful.md).
# hbird tuned for speed in the same setting is scenarios/paper_noilc_gust.yaml.
name: paper_table4_noilc
description: Table 4 NO-ILC as the paper ran it (Q = 0.1 fixed, R fitted) on the realistic stand, 4 rad/s loop, injected torque from trial 1
seed: 0
paper_table: 4
trials: 10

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
    r: 10.4412      # 1/(N m)^2, fitted (Table 3's fit: 7.23)
    q_growth: 1.0   # Q fixed, as the paper states it
    solver: riccati

disturbances:
  # The paper's injected torque, exp(-0.1 t) (sin t, cos t, 0) for 2..6 s,
  # repeating (the realistic stand makes 10% of it new each trial). Scale
  # from trial 1: hbird's roll and pitch norms 2.72 / 1.38 against the
  # paper's 2.834 / 1.277 (faithful.md has the scan).
  - type: paper_gust
    scale_nm: -0.0325
    frame: body
    repeating: true

output:
  directory: runs/paper_table4_noilc
