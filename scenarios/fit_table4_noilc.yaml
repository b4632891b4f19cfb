# `hbird fit` against the paper's Table 4 (the experiment, with the gust),
# NO-ILC with Q_k (Q = 0.1, R and the growth of Q_k from Table 3): fits the growth of Q_k (Q = 0.1 and R as calibrated on Table 3) and the strength of the part of the wind that does
# not repeat from trial to trial - the stand's air is never the same twice,
# which is what stops learning at Table 4's plateau. That strength is the
# body's drag area CdA (aerodynamics.drag_area_m2: the README's estimate is
# 0.01 m^2, order of magnitude) under moderate Dryden turbulence, a new
# realisation each trial. The loop is the one calibrated on Table 3.
# The result is scenarios/paper_table4_noilc.yaml.
#   build/hbird fit scenarios/fit_table4_noilc.yaml
name: fit_table4_noilc
description: Calibrates paper_table4_noilc against Table 4 (NO-ILC, with disturbance)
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

# Calibrated on Table 3 (scenarios/paper_table3_gilc.yaml): w_n 0.50 rad/s,
# damping ratio 0.23.
feedback:
  enabled: true
  kp_nm_per_rad: [0.00265557, 0.00265557, 0.2]
  kd_nms_per_rad: [0.00241453, 0.00241453, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: norm-optimal
  settings: {q: 0.1, r: 2.3e4, q_growth: 1.4, solver: 1}

disturbances:
  # The paper's injected torque (repeating), as in paper_*_gust.yaml.
  - type: paper_gust
    scale_nm: 0.005
    frame: body
    repeating: true
  # The air of the lab: turbulence only (no mean wind), new every trial.
  - type: dryden
    severity: moderate
    height_m: 6.096
    airspeed_floor_mps: 1.0
    wind_mps: [0.0, 0.0, 0.0]
    repeating: false

aerodynamics:
  drag_area_m2: 0.003

fit:
  parameters:
    law.settings.q_growth: {range: [1.0, 3.0], start: 1.4}   # Q_{k+1} / Q_k
    aerodynamics.drag_area_m2: {range: [1.0e-4, 0.05], log: true, start: 0.003}
  target: {table: table4-noilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 25, seed: 1}

output:
  directory: runs/fit_table4_noilc
