# Gradient ILC with the optimal iteration-varying gain (eq. 35) on the stand:
# the setting of the paper's Table 3
# (Foudeh, Luk & Whidborne 2020, simulation without disturbance).
#
# Reference: one period of a sine on roll and pitch, switched on at 1 s and
# off at 9 s. The sine is zero there, so the value is continuous, but its
# slope jumps at both ends (the paper's "non-smooth" Fig. 4 reference).
# The paper gives neither amplitude nor sample rate; the amplitude
# 0.096 rad makes the trial-1 error 2-norm over our 1000 samples
# 0.096 * sqrt(400) = 1.92, the paper's trial-1 value, so the norms can be
# set beside Table 3 directly.
#
# Loop: the ILC acts on the attitude loop closed by a PD stabiliser (per
# physics step, about level). On the open double integrator the simultaneous
# roll and pitch motion is learnt by the gradient law only slowly: G of the
# open double integrator is badly conditioned, and the gradient step moves
# each mode at a rate set by its singular value squared. The stabiliser flattens G over the reference band.
name: paper_gilc
description: Gradient ILC with optimal gain (eq. 35), Table 3 setting (no disturbance), PD-stabilised stand
seed: 0
trials: 16

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler
  # RotorS's rotor limit for its k_f (the MJCF's value). Table 2's "200" is
  # AscTec's 0..200 motor command (200 = 8600 rpm = 900.6 rad/s), not rad/s.
  # Torques are mixed about hover (collective_thrust_n -1: m g).
  omega_max_rad_s: 838

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

# Natural frequency sqrt(kp / I) = 4.3 rad/s, damping ratio 0.7. kp is kept
# low because the stabiliser pulls toward level: the ILC input must supply
# kp * r = 0.02 N m, well inside the 0.45 N m roll authority about hover.
feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

# The paper's own model: eqs. 54-57 linearised, Table 2 values, discretised
# exactly (zero-order hold) with the stabiliser closed around it.
controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient-optimal
  settings:
    zeta: 1.0e-8  # weight on beta_k^2 in eq. 30

output:
  directory: runs/paper_gilc
