# The paper's Table 4, G-ILC (its experiment on the real stand, with the
# injected torque), with the paper's law: fixed-gain gradient ILC (eq. 28;
# the paper: "the best performance was found with beta = 0.1"). hbird tuned
# for speed in the same setting is scenarios/paper_gilc_gust.yaml.
#
# Fitted with `hbird fit scenarios/fit_table4_gilc.yaml` (40 campaigns,
# every parameter identifiable), since the paper gives neither its stand's
# loop nor the torque's scale nor beta's units:
# - step beta_relative = 0.333 (G normalised to sigma_max = 1, so 2 is the
#   monotone bound; the paper's 0.1 in its own units);
# - PD loop: natural frequency sqrt(kp / I) = 0.57 rad/s, close to the
#   0.50 rad/s calibrated on Table 3's simulation; damping ratio 0.04, kd at
#   the lower end of its range (a bare stand's own damping is 2e-4 N m s/rad):
#   the data asks for the least damping the fit allowed;
# - injected torque scale 1.71e-4 N m (peak 1.4e-4 N m at 2 s).
# No non-repeating disturbance is needed: Table 4's slowing curve (per-trial
# ratio 0.85, 0.90, 0.98) is what a fixed gain does on a G whose singular
# values spread, learning the weak directions slowly.
name: paper_table4_gilc
description: Table 4 G-ILC as the paper ran it (fixed beta, eq. 28), stand loop, step and torque scale fitted to Table 4
seed: 0
paper_table: 4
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
  kp_nm_per_rad: [0.00350618, 0.00350618, 0.2]
  kd_nms_per_rad: [0.000500383, 0.000500383, 0.085]

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: gradient
  settings: {beta_relative: 0.33331}

disturbances:
  # The paper's injected torque, exp(-0.1 t) (sin t, cos t, 0) for 2..6 s,
  # repeating; its scale (N m) fitted.
  - type: paper_gust
    scale_nm: 1.71193e-4
    frame: body
    repeating: true

output:
  directory: runs/paper_table4_gilc
