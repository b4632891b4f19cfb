# Norm-optimal ILC on the open stand (no stabiliser), otherwise the setting
# of scenarios/paper_noilc.yaml (Table 3 reference, 16 trials).
#
# On the open double integrators, roll and pitch moving together couple
# through the ZYX Euler kinematics (e.g. yaw grows as roll * pitch / 2), a
# second-order effect the linear model lacks. With the default input weight
# r = 1e-4 the first update removes ~99.9% of the error and the nonlinear
# residual then makes trial 3 worse than trial 2. A heavier input weight
# (r = 300, 1/(N m)^2) learns more gently and decreases every trial, ending
# near 1.4% of trial 1 (README, "Results").
name: open_loop_noilc
description: Norm-optimal ILC on the open (unstabilised) stand, as the paper ran it
seed: 0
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

# No stabiliser: the ILC acts on the three open double integrators.
feedback:
  enabled: false

# The paper's own model: eqs. 54-57 linearised, Table 2 values, discretised
# exactly (zero-order hold) with the stabiliser closed around it.
controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings:
    q: [1.0, 1.0, 1.0]        # 1/rad^2
    r: [300.0, 300.0, 300.0]  # 1/(N m)^2, see above
    # riccati: the O(N) Riccati solver, exact to round-off (tested against
    # the dense one) and about a thousand times faster to set up.
    solver: riccati

output:
  directory: runs/open_loop_noilc
