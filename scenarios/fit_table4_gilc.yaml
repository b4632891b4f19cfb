# `hbird fit` of Table 4's G-ILC on the stand and loop of Table 3's faithful
# scenarios (not fitted). The law is the paper's, fixed-gain gradient ILC
# (eq. 28); its beta, whose unit the paper does not give, is fitted inside
# the range the paper says it searched, 0.01 to 1.0 (read with G normalised,
# sigma_max(G) = 1). The injected torque exp(-0.1 t) (sin t, cos t, 0) has
# no unit, scale or sign in the paper: its scale comes from the one thing
# the table says about it, the trial-1 norms of both columns (2.834 roll,
# 1.277 pitch against 1.92 without it): a scan of trial 1 alone
# (faithful.md) gives -0.0325 N m (roll 2.72, pitch 1.38). Fitting it here
# instead, to the pitch ratios only, ends at its range end (they barely
# depend on it). The result is scenarios/paper_table4_gilc.yaml.
#   build/hbird fit scenarios/fit_table4_gilc.yaml -j 2
name: fit_table4_gilc
description: Fits beta of paper_table4_gilc (eq. 28; realistic stand, 4 rad/s loop, injected torque from trial 1) to Table 4 (G-ILC)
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
  name: gradient
  settings: {beta_relative: 0.1}   # eqs. 28-29

disturbances:
  - type: paper_gust
    scale_nm: -0.0325  # N m, from Table 4's trial 1 (above)
    frame: body
    repeating: true

fit:
  parameters:
    # The paper: "an optimal value of gain, beta, is chosen between 0.01
    # and 1.0"; it used 0.1 in its own units.
    law.settings.beta_relative: {range: [0.01, 1.0], log: true}
  target: {table: table4-gilc, channel: pitch}
  optimiser: {algorithm: cobyla, max_evaluations: 14, seed: 1}

output:
  directory: runs/fit_table4_gilc
