# `hbird fit` against the paper's Table 4 (the experiment, with the gust),
# fixed-gain G-ILC (eq. 28; the paper: beta = 0.1): fits the step of the fixed-gain gradient law (the paper's beta = 0.1, eq. 28) and the strength of the part of the wind that does
# not repeat from trial to trial - the stand's air is never the same twice,
# which is what stops learning at Table 4's plateau. That strength is the
# body's drag area CdA (aerodynamics.drag_area_m2: the README's estimate is
# 0.01 m^2, order of magnitude) under moderate Dryden turbulence, a new
# realisation each trial. The real stand's loop is fitted too: Table 4 is an
# experiment, and a loop as soft as Table 3's simulation calibration would
# be tipped over by the gust.
# The result is scenarios/paper_table4_gilc.yaml.
#   build/hbird fit scenarios/fit_table4_gilc.yaml
name: fit_table4_gilc
description: Calibrates paper_table4_gilc against Table 4 (G-ILC, with disturbance)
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

feedback:
  enabled: true
  kp_nm_per_rad: [0.05, 0.05, 0.2]
  kd_nms_per_rad: [0.03, 0.03, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient
  settings: {beta_relative: 0.2}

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
  drag_area_m2: 0.01

fit:
  parameters:
    # The paper's fixed beta (0.1 in units it does not state), here as the
    # step for G normalised to sigma_max = 1; monotone below 2.
    law.settings.beta_relative: {range: [0.02, 1.9], log: true, start: 0.2}
    feedback.kp_nm_per_rad: {range: [0.002, 0.4], log: true, start: 0.05, format: "[{}, {}, 0.2]"}
    feedback.kd_nms_per_rad: {range: [0.002, 0.2], log: true, start: 0.03, format: "[{}, {}, 0.085]"}
    aerodynamics.drag_area_m2: {range: [1.0e-3, 0.1], log: true, start: 0.01}
  target: {table: table4-gilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 40, seed: 1}

output:
  directory: runs/fit_table4_gilc
