# Learn a manoeuvre, then add a payload at trial 9 and watch the law re-learn.
#
# Trials 1-8 learn the Table 3 manoeuvre (roll and pitch sines) with
# norm-optimal ILC on the PD-stabilised stand. From trial 9 the vehicle
# carries a payload slung 1 cm below the pivot: 40% more roll and pitch
# inertia and 20% more yaw inertia (a battery-sized mass at the arms'
# radius), and a CoM 1 cm lower. The controller is not told (model: fixed,
# as on a real rig): it goes on learning with the nominal model, and the
# error climbs at trial 9, then falls again. Run with --set
# events[0].model=follows to give the controller the payload's model.
name: events_payload
description: Norm-optimal ILC re-learning after a payload is added at trial 9 (the model is not told)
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
    # Ten times paper_noilc's r: with 1e-4 the nominal model's bolder steps
    # settle at a plateau ten times higher once the payload is on (about
    # 5e-3 rad, reached after a dip at trial 12).
    r: [1.0e-3, 1.0e-3, 1.0e-3]  # 1/(N m)^2

events:
  - name: payload
    from_trial: 9
    set:
      perturbation.inertia_scale: [1.4, 1.4, 1.2]
      perturbation.com_offset_m: [0.0, 0.0, -0.01]
    model: fixed
