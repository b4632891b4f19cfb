# The paper's Table 3, G-ILC (simulation, no disturbance), with the paper's
# own law and gain - hbird tuned for speed in the same setting is
# scenarios/paper_gilc.yaml.
#
# Law as the paper ran it: gradient ILC with the optimal gain of eq. 35 and
# its assumption IV - "beta_old is heuristically selected for the first
# step", then beta_new(k) of eq. 35. The paper's beta = 0.1 is read in units
# where the lifted G is normalised to sigma_max(G) = 1 (law.settings.
# first_beta_relative; gradient_law.h says why hbird's raw units cannot carry
# it: there the bound 2 / sigma_max^2 is 0.08 at kp = 0.2 N m/rad).
#
# Loop: the paper gives no inner loop or bandwidth, and convergence speed is
# set mostly by it (README, "Sensitivity"). The PD gains below were
# calibrated against Table 3 with `hbird fit` (scenarios/fit_table3_gilc.yaml),
# a soft loop: natural frequency and damping stated beside them.
#
# Reference: one period of a sine on roll and pitch from 1 s to 9 s; the sine
# is zero there, so the value is continuous and only its slope jumps (the
# paper's "non-smooth" Fig. 4). Amplitude 0.096 rad makes the trial-1 error
# 2-norm over 1000 samples 0.096 * sqrt(400) = 1.92, the paper's value.
name: paper_table3_gilc
description: Table 3 G-ILC as the paper ran it (eq. 35 with a fixed first step beta = 0.1 normalised), calibrated soft PD loop
seed: 0
paper_table: 3
trials: 16

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

# From `hbird fit scenarios/fit_table3_gilc.yaml` (40 campaigns from
# mid-range, then 60 from there): roll/pitch natural frequency
# sqrt(kp / I) = 0.50 rad/s, damping ratio kd / (2 sqrt(kp I)) = 0.094 - a
# soft, lightly damped attitude hold, a ninth of the speed-tuned loop's
# 4.3 rad/s; kd sits at the lower end of the range the fit allowed.
# Yaw keeps the shipped gains.
feedback:
  enabled: true
  kp_nm_per_rad: [0.00263251, 0.00263251, 0.2]
  kd_nms_per_rad: [0.001, 0.001, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient-optimal
  settings:
    # Weight on beta_k^2 in eq. 30 (rad^6 / (N m)^4; the paper: "small").
    # Fitted, at the top of its range; ||G G^T e_1||^2 is up to
    # (sigma_max^2 ||e_1||)^2 = (559^2 * 1.92)^2 = 4e11, so zeta only
    # shortens the later steps, once the error is small.
    zeta: 1.0e8
    first_beta_relative: 0.1   # the paper's beta, G normalised (assumption IV)
    first_trials: 1

output:
  directory: runs/paper_table3_gilc
