# A reference switch at trial 12, with the law reset.
#
# Norm-optimal ILC learns the Table 3 manoeuvre for 11 trials; from trial 12
# roll follows a different manoeuvre: a minimum-jerk move to 0.1 rad and
# back. Pitch keeps its sine.
#
# Here the law is reset at trial 12: the input starts again from zero, so
# trial 12's roll error is a first trial's, and pitch loses what it had
# learnt too. Compare events_reference_switch.yaml, which keeps the input.
name: events_reference_switch_reset
description: Norm-optimal ILC; roll's reference switches at trial 12, the law reset
seed: 0
trials: 20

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
  name: norm-optimal
  settings:
    q: [1.0, 1.0, 1.0]           # 1/rad^2
    r: [1.0e-4, 1.0e-4, 1.0e-4]  # 1/(N m)^2

events:
  - name: new roll manoeuvre
    from_trial: 12
    reset_law: true
    set:
      reference.roll:
        - {type: minimum_jerk, from_rad: 0.0, to_rad: 0.1, duration_s: 3.0, start_s: 1.0}
        - {type: minimum_jerk, from_rad: 0.0, to_rad: -0.1, duration_s: 3.0, start_s: 5.0}
