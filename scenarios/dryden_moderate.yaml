# Norm-optimal ILC on the stabilised stand (the loop and reference of
# scenarios/paper_noilc.yaml) outdoors: a 2 m/s mean wind along x plus
# moderate Dryden turbulence (MIL-F-8785C, W20 = 30 kt) at 20 ft, with a
# new realisation every trial. ILC learns the mean wind's effect, which
# repeats, but not the gusts, which do not: the error stops falling at the
# level the gusts set (compare repeating: true).
name: dryden_moderate
description: Norm-optimal ILC under moderate Dryden turbulence, a new realisation every trial
seed: 0
trials: 10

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
  name: norm-optimal
  settings:
    q: [1.0, 1.0, 1.0]        # 1/rad^2
    r: [1.0e-4, 1.0e-4, 1.0e-4]  # 1/(N m)^2
    # 1: the O(N) Riccati solver, exact to round-off (tested against the
    # dense one, solver 0) and about a thousand times faster to set up.
    solver: 1

# Wind becomes force and torque through `aerodynamics` (defaults: body
# drag CdA = 0.01 m^2 at 0.02 m above the pivot, RotorS rotor drag).
disturbances:
  - type: dryden
    severity: moderate
    height_m: 6.096           # 20 ft
    airspeed_floor_mps: 1.0   # a stand does not fly; the filters need V > 0
    wind_mps: [2.0, 0.0, 0.0]
    repeating: false

output:
  directory: runs/dryden_moderate
