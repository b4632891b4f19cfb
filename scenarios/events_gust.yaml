# A repeating gust that appears at trial 5.
#
# Gradient ILC with the optimal gain (eq. 35) learns the Table 3 manoeuvre
# in still air for four trials; from trial 5 the paper's gust (a decaying
# rotating torque between 2 s and 6 s, the same every trial) acts on the
# stand. The error jumps at trial 5, and since the gust repeats, the law
# learns to cancel it as well.
name: events_gust
description: Gradient-optimal ILC; the paper's repeating gust appears at trial 5
seed: 0
trials: 16

plant:
  model_file: ../models/hummingbird_stand.xml

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: analytic

law:
  name: gradient-optimal
  settings:
    zeta: 1.0e-8

events:
  - name: gust
    from_trial: 5
    set:
      disturbances: [{type: paper_gust, scale_nm: 0.005, repeating: true}]
