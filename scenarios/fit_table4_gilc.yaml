# `hbird fit` against the paper's Table 4 (the experiment, with the gust),
# fixed-gain G-ILC (eq. 28; the paper: beta = 0.1): fits the step (as
# beta_relative, G normalised to sigma_max = 1), the real stand's PD loop
# (kp, kd) and the scale of the paper's injected torque, which the paper
# does not give. Table 4's slowing curve (per-trial ratio 0.85, 0.90, 0.98)
# is what a fixed gain gives on a G whose singular values spread: the
# directions with small gain are learnt slowly. The result is
# scenarios/paper_table4_gilc.yaml.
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
  kp_nm_per_rad: [0.00316, 0.00316, 0.2]
  kd_nms_per_rad: [0.001, 0.001, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient
  settings: {beta_relative: 0.41}

disturbances:
  # The paper's injected torque, exp(-0.1 t) (sin t, cos t, 0) for 2..6 s,
  # repeating; its scale (N m) is fitted.
  - type: paper_gust
    scale_nm: 1.0e-4
    frame: body
    repeating: true

fit:
  parameters:
    # The paper's fixed beta (0.1 in units it does not state), here as the
    # step for G normalised to sigma_max = 1; monotone below 2.
    law.settings.beta_relative: {range: [0.02, 1.9], log: true, start: 0.41}
    feedback.kp_nm_per_rad: {range: [0.0005, 0.2], log: true, start: 0.00316, format: "[{}, {}, 0.2]"}
    feedback.kd_nms_per_rad: {range: [0.0005, 0.2], log: true, start: 0.001, format: "[{}, {}, 0.085]"}
    disturbances: {range: [1.0e-5, 1.0e-3], log: true, start: 1.0e-4, format: "[{type: paper_gust, scale_nm: {}, frame: body, repeating: true}]"}
  target: {table: table4-gilc, channel: pitch}
  optimiser: {algorithm: bobyqa, max_evaluations: 40, seed: 1}
  # 4 parameters for Table 4's 3 ratios: the data cannot determine them (a
  # second start finds kp 0.0236 and a 3.4x larger gust that also passes).
  # Kept, marked, as the record of how the earlier Table 4 scenario was made.
  allow_underdetermined: true

output:
  directory: runs/fit_table4_gilc
