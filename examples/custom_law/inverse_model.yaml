# The inverse-model law of this example's plugin on the PD-stabilised stand
# (paper_gilc's setting, 6 trials of 4 s). Run with the plugin the example
# builds:  hbird run inverse_model.yaml --plugin build/inverse_model_law.so
# (or list it here: plugins: [build/inverse_model_law.so], relative to this
# file, and run with --allow-plugins). With gain 0.5 theory says each trial halves the error, as long as
# the linearised model matches the simulated stand; it does to 1% here
# (ratios 0.503, 0.500, 0.500, ...). The amplitude is small because G^-1
# asks for large torques where the sine switches on (its slope jumps): at
# 0.05 rad they exceed the rotors' authority, the clipped trials no longer
# follow the linear model and learning stalls near 17%.
name: inverse_model
description: Inverse-model ILC (a plugin law), error scaled by |1 - gain| per trial
seed: 0
trials: 6

plant:
  model_file: ../../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 4.0

reference:
  roll:  {type: sine, amplitude_rad: 0.01, start_s: 0.5, period_s: 3.0}
  pitch: {type: sine, amplitude_rad: 0.01, start_s: 0.5, period_s: 3.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

# The MJCF linearised, so G is the simulated stand's own small-angle model.
controller_model:
  source: linearised

law:
  name: inverse-model
  settings:
    gain: 0.5

output:
  directory: runs/inverse_model
