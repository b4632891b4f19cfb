<!--
  AscTec Hummingbird on a three-axis test stand (roll, pitch, yaw only).

  Sources
  - Mass, inertia, arm length and rotor inertia: Foudeh, Luk & Whidborne,
    Energies 13(12):3223 (2020), Table 2.
  - Thrust and drag coefficients (the paper gives none): RotorS
    (ethz-asl/rotors_simulator, rotors_description/urdf/hummingbird.xacro):
    thrust k_f = 8.54858e-6 N/(rad/s)^2 and moment constant k_m = 0.016 m, so
    the yaw drag coefficient is d = k_m * k_f = 1.367773e-7 N m/(rad/s)^2.
    RotorS also places the rotors 0.01 m above the body; we do the same.
  - Rotor speed limit Omega_max = 838 rad/s, RotorS's max_rot_velocity for
    the same rotors as k_f (the pair was identified together). Table 2's
    "Omega_max = 200" is AscTec's motor command scale 0..200, not rad/s: the
    AscTec SDK maps a command c to (25 + 175 c / 200) * 43 rpm, so 200 is
    8600 rpm = 900.6 rad/s; 838 rad/s is command 184. At 200 rad/s four
    rotors would lift 1.37 N, a quarter of the weight m g = 5.37 N; hover
    needs 396 rad/s per rotor (command 72), a thrust-to-weight ratio of 4.5
    at 838 rad/s. hbird's scenarios can set plant.omega_max_rad_s.
  - Stand: a steel post with a precision spherical rolling joint at its top
    (paper, section 4.2). Its damping and friction are not given there:
    they are the scenario's (plant.joint_damping_nms_per_rad,
    plant.joint_frictionloss_nm, set by stand.preset), zero in this file.

  Frames: world z up. Body axes x forward, y left, z up. Roll, pitch and yaw
  are torques / rotations about body +x, +y, +z.

  Rotors ("+" layout, numbered so that the paper's eq. 53 holds literally for
  torques about these axes, with the yaw row's alternating signs):
      u1 = b (W1 + W2 + W3 + W4)        W_i = Omega_i^2, the control
      u2 = l b (W2 - W4)                rotor 2 on +y (left), 4 on -y (right)
      u3 = l b (W1 - W3)                rotor 1 on -x (aft),  3 on +x (front)
      u4 = d (W1 - W2 + W3 - W4)        rotors 1, 3 spin clockwise seen from
                                        above (their drag reacts on the body
                                        about +z); 2, 4 counter-clockwise
  Each actuator is a site transmission whose gear is the wrench per unit
  control: force b along the site's z, torque +-d about it. ctrl = Omega^2 in
  (rad/s)^2, limited to [0, Omega_max^2] = [0, 838^2].

  The whole moving assembly is one rigid body whose inertial element is the
  paper's Table 2 (rotors included), with its CoM at the pivot by default: a
  CoM above the pivot makes the stand an inverted pendulum. Rotor spin inertia
  J_p enters only through the gyroscopic torque, which hbird's plant adds
  (custom numeric hbird_rotor_inertia_kgm2); the rotors here are visual.
-->
<mujoco model="hummingbird_stand">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>

  <!-- 1 ms physics step; hbird scenarios override timestep and integrator. -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <!-- One body, three dofs: a small stack (mjtNums) keeps mj_makeData and
       mj_resetData cheap; the default would be about 10 MB. -->
  <size nstack="100000"/>

  <custom>
    <!-- Paper, Table 2: rotor moment of inertia about its spin axis. -->
    <numeric name="hbird_rotor_inertia_kgm2" data="47e-6"/>
  </custom>

  <visual>
    <global offwidth="1280" offheight="720" azimuth="135" elevation="-20"/>
    <quality shadowsize="4096"/>
    <map znear="0.01"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.45 0.6 0.8"
             rgb2="0.05 0.07 0.1" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36"
             rgb2="0.26 0.28 0.3" width="256" height="256" mark="edge"
             markrgb="0.4 0.42 0.44"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.15"/>
    <material name="steel" rgba="0.12 0.12 0.13 1" specular="0.6" shininess="0.6"/>
    <material name="frame" rgba="0.15 0.15 0.16 1" specular="0.3"/>
    <material name="hub" rgba="0.85 0.55 0.1 1" specular="0.4"/>
    <material name="front" rgba="0.85 0.1 0.1 1"/>
    <material name="prop_cw" rgba="0.2 0.45 0.9 0.55"/>
    <material name="prop_ccw" rgba="0.25 0.8 0.35 0.55"/>
  </asset>

  <default>
    <!-- Nothing touches anything: the stand constrains the body by its joint. -->
    <geom contype="0" conaffinity="0" mass="0"/>
    <site size="0.005" rgba="1 1 1 0"/>
    <default class="rotor">
      <!-- [0, Omega_max^2], Omega_max = 838 rad/s (RotorS). -->
      <general ctrlrange="0 702244"/>
    </default>
    <default class="arm">
      <geom type="capsule" size="0.006" material="frame"/>
    </default>
    <default class="prop">
      <geom type="cylinder" size="0.1 0.002"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="1.5 -1.5 3.5" dir="-0.4 0.4 -1" directional="true"
           castshadow="true" diffuse="0.8 0.8 0.8"/>
    <light name="fill" pos="-2 1 2.5" dir="0.5 -0.2 -1" directional="true"
           castshadow="false" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" size="3 3 0.05" material="floor"/>

    <!-- Default camera for videos: looks at the pivot from front-right,
         0.95 m away, so the vehicle (0.54 m across the props) fills the
         middle of a side-by-side pane between the text and the plot. -->
    <camera name="stand" pos="0.725 -0.52 1.327" xyaxes="0.58 0.81 0 -0.28 0.2 0.94"/>
    <camera name="top" pos="0 0 2.2" xyaxes="1 0 0 0 1 0"/>

    <!-- The test stand: base plate and a steel post up to the pivot. -->
    <geom name="base" type="cylinder" pos="0 0 0.01" size="0.18 0.01" material="steel"/>
    <geom name="post" type="cylinder" fromto="0 0 0.02 0 0 0.955" size="0.018" material="steel"/>
    <geom name="bearing" type="sphere" pos="0 0 0.97" size="0.025" material="steel"/>

    <!-- The Hummingbird; its frame origin is the pivot (the ball centre). -->
    <body name="hummingbird" pos="0 0 1.0">
      <!-- Spherical bearing, ideal here: damping and friction come from the
           scenario (stand.preset). No joint range: MuJoCo's ball-joint limit
           bounds the total rotation angle, yaw included, while a stand's
           stop limits tilt only; hbird ends a trial at
           plant.tilt_limit_rad instead. -->
      <joint name="stand_ball" type="ball" damping="0" frictionloss="0"/>
      <!-- Paper, Table 2 (whole vehicle, rotors included), CoM at the pivot. -->
      <inertial pos="0 0 0" mass="0.547" diaginertia="10.7e-3 10.7e-3 18.4e-3"/>

      <!-- Visual frame: hub, battery, two crossed arms, motor pods, props. -->
      <geom name="hub" type="box" pos="0 0 0.015" size="0.045 0.045 0.012" material="hub"/>
      <geom name="battery" type="box" pos="0 0 -0.005" size="0.05 0.022 0.01" material="frame"/>
      <geom name="arm_x" class="arm" fromto="-0.168 0 0.01 0.168 0 0.01"/>
      <geom name="arm_y" class="arm" fromto="0 -0.168 0.01 0 0.168 0.01"/>
      <geom name="nose" type="sphere" pos="0.168 0 0.01" size="0.012" material="front"/>
      <geom name="motor1" type="cylinder" pos="-0.168 0 0.012" size="0.011 0.012" material="steel"/>
      <geom name="motor2" type="cylinder" pos="0 0.168 0.012" size="0.011 0.012" material="steel"/>
      <geom name="motor3" type="cylinder" pos="0.168 0 0.012" size="0.011 0.012" material="steel"/>
      <geom name="motor4" type="cylinder" pos="0 -0.168 0.012" size="0.011 0.012" material="steel"/>
      <!-- Props 8" (0.1 m radius, RotorS), 0.01 m above the arms. -->
      <geom name="prop1" class="prop" pos="-0.168 0 0.026" material="prop_cw"/>
      <geom name="prop2" class="prop" pos="0 0.168 0.026" material="prop_ccw"/>
      <geom name="prop3" class="prop" pos="0.168 0 0.026" material="prop_cw"/>
      <geom name="prop4" class="prop" pos="0 -0.168 0.026" material="prop_ccw"/>

      <!-- Thrust points: arm length l = 0.168 m (Table 2). -->
      <site name="rotor1" pos="-0.168 0 0.02"/>
      <site name="rotor2" pos="0 0.168 0.02"/>
      <site name="rotor3" pos="0.168 0 0.02"/>
      <site name="rotor4" pos="0 -0.168 0.02"/>
    </body>
  </worldbody>

  <actuator>
    <!-- gear = (0 0 b 0 0 +-d): thrust b W along z, drag torque +-d W about z. -->
    <general name="rotor1" class="rotor" site="rotor1" gear="0 0 8.54858e-6 0 0 1.367773e-7"/>
    <general name="rotor2" class="rotor" site="rotor2" gear="0 0 8.54858e-6 0 0 -1.367773e-7"/>
    <general name="rotor3" class="rotor" site="rotor3" gear="0 0 8.54858e-6 0 0 1.367773e-7"/>
    <general name="rotor4" class="rotor" site="rotor4" gear="0 0 8.54858e-6 0 0 -1.367773e-7"/>
  </actuator>
</mujoco>
