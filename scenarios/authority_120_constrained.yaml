# Learning within the rotor limits (issue 19 part 2; docs/constrained.md):
# on the open stand (no stabiliser, so the learnt torque is the torque the
# rotors must give) a yaw sine whose acceleration needs about 120% of the
# rotors' yaw authority about hover (0.086 N m on the nominal stand; hbird
# validate: 0.104 N m needed, and the unconstrained law's learnt yaw torque
# peaks at 0.102 N m, 119%). The
# constrained norm-optimal law plans inside +-authority (its default limit);
# `--set law.name=norm-optimal` flies the same campaign with today's law,
# which plans past the limit and is clipped by the rotors.
name: authority_120_constrained
description: Constrained norm-optimal ILC on a yaw sine needing ~120% of the rotors' yaw authority, open stand
seed: 0
trials: 12

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler

timing:
  sample_period_s: 0.01
  trial_length_s: 4.0

reference:
  yaw: {type: sine, amplitude_rad: 0.018, start_s: 0.5, period_s: 1.0, periods: 3, taper_s: 0.3}

feedback:
  enabled: false

controller_model:
  source: analytic
  discretisation: zoh

law:
  name: constrained-norm-optimal
  settings:
    r: 1.0e-4

output:
  directory: runs/authority_120_constrained
