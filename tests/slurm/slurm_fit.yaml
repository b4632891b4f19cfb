# A tiny fit for the job-script tests of `hbird fit --emit-slurm`
# (fit_tasks_by_hand_test.sh, slurm_sweep_test.sh): one parameter, 2 starts
# and 2 bootstrap replicas of a 4-trial campaign of 2 s at 20 ms, against
# made-up norms (slurm_fit_measured.csv: the fit need not recover anything,
# only give the same fit.json however it is run). A few seconds.
name: slurm_fit
trials: 4
plant: {model_file: ../../models/hummingbird_stand.xml}
timing: {sample_period_s: 0.02, trial_length_s: 2.0}
reference:
  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}
controller_model: {source: analytic}
law: {name: norm-optimal, settings: {q: 1.0, r: 1.0, solver: 1}}
fit:
  parameters:
    law.settings.r: {range: [0.05, 5], log: true}
  target: {csv: slurm_fit_measured.csv, channel: pitch, relative_uncertainty: 0.02}
  optimiser: {algorithm: bobyqa, max_evaluations: 5, seed: 2, starts: 2}
  bootstrap: {replicas: 2, max_evaluations: 4}
