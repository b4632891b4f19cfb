# paper_gilc (gradient ILC with the optimal gain of eq. 35, the PD-stabilised
# stand) on the realistic stand: every imperfection of stand.preset
# realistic (README: The stand), each one a key below that can be switched
# off on its own (e.g. --set measurement.bias_rad=[0,0,0]).
#
# CoM 2 cm above the ball: an inverted pendulum of stiffness m g h = 0.107
# N m/rad, beaten by the stabiliser's kp = 0.2 N m/rad. The controller's
# model is the MJCF linearised, which knows the CoM offset and damping; the
# friction, the sensor's noise and bias, the scatter of the initial state
# and the non-repeating share of the gust it does not know.
#
# The bias of the attitude estimate is learnt as if it were real: the law
# drives the measured angle onto the reference, so the true angle ends off
# by the bias and the true error cannot fall below it (the plateau).
name: realistic_stand
description: G-ILC (eq. 35) on the realistic stand (CoM above the pivot, friction, IMU noise and bias, trial-to-trial scatter), paper gust
seed: 1
trials: 10

stand:
  preset: realistic

plant:
  model_file: ../models/hummingbird_stand.xml
  timestep_s: 0.001
  integrator: euler
  omega_max_rad_s: 838  # RotorS; Table 2's 200 is AscTec's command scale

timing:
  sample_period_s: 0.01
  trial_length_s: 10.0

reference:
  roll:  {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  pitch: {type: sine, amplitude_rad: 0.096, start_s: 1.0, period_s: 8.0}
  yaw:   {type: zero}

feedback:
  enabled: true
  kp_nm_per_rad: [0.2, 0.2, 0.2]
  kd_nms_per_rad: [0.065, 0.065, 0.085]

controller_model:
  source: linearised

law:
  name: gradient-optimal
  settings:
    zeta: 1.0e-8

# The paper's gust (Table 4's setting), repeating; the stand's
# disturbance_variation (10%) makes part of it new every trial.
disturbances:
  - type: paper_gust
    scale_nm: 0.005

output:
  directory: runs/realistic_stand
