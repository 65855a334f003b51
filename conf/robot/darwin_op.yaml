# Robotis DARwIn-OP (paper 2). 20 Dynamixel MX-28 servos, joints listed in Robotis ID order 1..20.
# Source: /work/shared/reference/robots.md (Robotis kinematics and mass table): leg side offset 37 mm,
# thigh 93, calf 93, ankle axis to sole 33.5, hip-yaw anchor 122.2 below the body origin, shoulders
# at +-82 lateral, upper arm 60, forearm to hand tip 129, neck 51 above the body origin; link masses
# as published (sum 2.925 kg), body inertia as published, other inertias from their boxes; foot box
# 105 x 66 x 13 mm. Link COMs (com_xyz_m): the Robotis CAD values of the Webots DARwIn-OP model,
# converted into these link frames by `python -m locomo.robots.darwin_op.cad_inertials` (sources
# and commits: docs/robots.md); the geoms stay boxes at their old places. MX-28: 2.5 N m stall torque, 5.76 rad/s no-load speed; kp_per_s = 15 1/s is the
# Robotis default P gain 32 (full output at ~22 deg error -> 5.76 rad/s / 0.39 rad).
# Joint angles follow the project convention (pitch about +y: hip flexion < 0, knee flexion > 0),
# zero = standing straight with the arms hanging down. servo_direction / servo_offset_deg map a
# Robotis position value (0..4095, centre 2048, 0.088 deg/unit) to that angle:
#   angle_deg = servo_direction * (value - 2048) * 360 / 4096 + servo_offset_deg
# Limits are the Robotis Kinematics CW/CCW limits mapped the same way (docs/robots.md explains the
# derivation: Robotis walking-module IK signs for the legs; 45 deg shoulder-roll and 90 deg elbow
# zero of the Robotis arm), except the hip pitch extension: 34 deg instead of 29, because ROBOTIS'
# own stock motion file commands up to 33.5 deg on the real robot (page 11 'b up', 91 'lie up').
defaults:
  - /schema/robot/robot@_here_
name: darwin_op
trunk_link: body
control_dt_s: 0.008
total_mass_kg: 2.9
standing_height_m: 0.4545
imu_xyz_m: [-0.01, 0.0, -0.03]
# Joint roles (locomo.robots.roles): role -> joint. Motion code finds joints only through these.
joint_roles:
  l_hip_yaw: l_hip_yaw
  l_hip_roll: l_hip_roll
  l_hip_pitch: l_hip_pitch
  l_knee: l_knee
  l_ankle_pitch: l_ankle_pitch
  l_ankle_roll: l_ankle_roll
  l_shoulder_pitch: l_shoulder_pitch
  l_shoulder_roll: l_shoulder_roll
  l_elbow: l_elbow
  r_hip_yaw: r_hip_yaw
  r_hip_roll: r_hip_roll
  r_hip_pitch: r_hip_pitch
  r_knee: r_knee
  r_ankle_pitch: r_ankle_pitch
  r_ankle_roll: r_ankle_roll
  r_shoulder_pitch: r_shoulder_pitch
  r_shoulder_roll: r_shoulder_roll
  r_elbow: r_elbow
  head_pan: head_pan
  head_tilt: head_tilt
# Perturbations (locomo.sim.perturb): every link's mass and inertia, and every servo's torque
# limit (not its damping), times these factors; 1.0 = the model as described here.
mass_scale: 1.0
torque_scale: 1.0
# Servo model (locomo.sim.servos): velocity (pybullet's position motor, every result so far) or
# torque (the MX-28's P controller and DC-motor law, docs/robots.md "The MX-28 torque model").
servo_model: velocity
links:
- name: body
  mass_kg: 0.9756
  com_xyz_m: [-0.019663, 0.0, -0.039444]
  inertia_diag_kgm2: [0.003108, 0.006379, 0.005332]
  geoms:
  - shape: box
    size_m: [0.1, 0.11, 0.106]
    xyz_m: [-0.02, 0.0, -0.035]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: neck
  mass_kg: 0.0244
  com_xyz_m: [-0.01657, -0.00071, 0.00142]
  inertia_diag_kgm2: [4.705e-06, 4.705e-06, 4.982e-06]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.033]
    xyz_m: [0.0, 0.0, -0.0165]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: head
  mass_kg: 0.158
  com_xyz_m: [0.018548, 0.000064, 0.007706]
  inertia_diag_kgm2: [0.0002383, 0.0002018, 0.0002268]
  geoms:
  - shape: box
    size_m: [0.085, 0.1, 0.09]
    xyz_m: [0.005, 0.0, 0.0168]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_shoulder
  mass_kg: 0.0259
  com_xyz_m: [0.01264, -0.00139, -0.01352]
  inertia_diag_kgm2: [3.291e-06, 3.291e-06, 2.698e-06]
  geoms:
  - shape: box
    size_m: [0.025, 0.025, 0.03]
    xyz_m: [0.0, 0.0, -0.008]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_upper_arm
  mass_kg: 0.1684
  com_xyz_m: [0.000734, -0.00066, -0.036239]
  inertia_diag_kgm2: [9.613e-05, 9.613e-05, 3.438e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.075]
    xyz_m: [0.0, 0.0, -0.03]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_forearm
  mass_kg: 0.0593
  com_xyz_m: [0.00251, 0.000834, -0.045838]
  inertia_diag_kgm2: [6.424e-05, 6.424e-05, 8.895e-06]
  geoms:
  # the forearm as the Webots DARwIn-OP model bounds it (see `hands:` below)
  - shape: box
    size_m: [0.036, 0.027, 0.113]
    xyz_m: [0.0, -0.0075, -0.073]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_hip_yaw_link
  mass_kg: 0.0271
  com_xyz_m: [0.01844, -0.00048, 0.0]
  inertia_diag_kgm2: [2.258e-06, 2.258e-06, 4.065e-06]
  geoms:
  - shape: box
    size_m: [0.03, 0.03, 0.03]
    xyz_m: [0.0, 0.0, 0.02]
    rgba: [0.35, 0.35, 0.38, 1.0]
    collision: false
- name: r_hip_roll_link
  mass_kg: 0.1671
  com_xyz_m: [-0.018242, -0.00008, -0.013873]
  inertia_diag_kgm2: [5.048e-05, 6.301e-05, 5.709e-05]
  geoms:
  - shape: box
    size_m: [0.05, 0.04, 0.045]
    xyz_m: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_thigh
  mass_kg: 0.119
  com_xyz_m: [0.000692, 0.000323, -0.062965]
  inertia_diag_kgm2: [9.792e-05, 0.0001016, 2.801e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.035, 0.07]
    xyz_m: [0.0, 0.0, -0.0465]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_shank
  mass_kg: 0.0703
  com_xyz_m: [0.006548, 0.000592, -0.053955]
  inertia_diag_kgm2: [5.785e-05, 5.785e-05, 1.435e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.07]
    xyz_m: [0.0, 0.0, -0.0465]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_ankle_link
  mass_kg: 0.1671
  com_xyz_m: [-0.018536, 0.000214, 0.013873]
  inertia_diag_kgm2: [5.048e-05, 6.301e-05, 5.709e-05]
  geoms:
  - shape: box
    size_m: [0.05, 0.04, 0.04]
    xyz_m: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_foot
  mass_kg: 0.0794
  com_xyz_m: [-0.000503, -0.009506, -0.025995]
  inertia_diag_kgm2: [2.994e-05, 7.407e-05, 0.0001018]
  geoms: []
- name: l_shoulder
  mass_kg: 0.0259
  com_xyz_m: [0.01264, 0.00139, -0.01352]
  inertia_diag_kgm2: [3.291e-06, 3.291e-06, 2.698e-06]
  geoms:
  - shape: box
    size_m: [0.025, 0.025, 0.03]
    xyz_m: [0.0, 0.0, -0.008]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_upper_arm
  mass_kg: 0.1684
  com_xyz_m: [0.000734, 0.00066, -0.036239]
  inertia_diag_kgm2: [9.613e-05, 9.613e-05, 3.438e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.075]
    xyz_m: [0.0, 0.0, -0.03]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_forearm
  mass_kg: 0.0593
  com_xyz_m: [0.00251, -0.000834, -0.045838]
  inertia_diag_kgm2: [6.424e-05, 6.424e-05, 8.895e-06]
  geoms:
  # the forearm as the Webots DARwIn-OP model bounds it (see `hands:` below)
  - shape: box
    size_m: [0.036, 0.027, 0.113]
    xyz_m: [0.0, 0.0075, -0.073]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_hip_yaw_link
  mass_kg: 0.0271
  com_xyz_m: [0.01844, 0.00048, 0.0]
  inertia_diag_kgm2: [2.258e-06, 2.258e-06, 4.065e-06]
  geoms:
  - shape: box
    size_m: [0.03, 0.03, 0.03]
    xyz_m: [0.0, 0.0, 0.02]
    rgba: [0.35, 0.35, 0.38, 1.0]
    collision: false
- name: l_hip_roll_link
  mass_kg: 0.1671
  com_xyz_m: [-0.018242, 0.00008, -0.013873]
  inertia_diag_kgm2: [5.048e-05, 6.301e-05, 5.709e-05]
  geoms:
  - shape: box
    size_m: [0.05, 0.04, 0.045]
    xyz_m: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_thigh
  mass_kg: 0.119
  com_xyz_m: [0.000692, -0.000323, -0.062965]
  inertia_diag_kgm2: [9.792e-05, 0.0001016, 2.801e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.035, 0.07]
    xyz_m: [0.0, 0.0, -0.0465]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_shank
  mass_kg: 0.0703
  com_xyz_m: [0.006548, -0.000592, -0.053955]
  inertia_diag_kgm2: [5.785e-05, 5.785e-05, 1.435e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.07]
    xyz_m: [0.0, 0.0, -0.0465]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_ankle_link
  mass_kg: 0.1671
  com_xyz_m: [-0.018536, -0.000214, 0.013873]
  inertia_diag_kgm2: [5.048e-05, 6.301e-05, 5.709e-05]
  geoms:
  - shape: box
    size_m: [0.05, 0.04, 0.04]
    xyz_m: [0.0, 0.0, 0.0]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_foot
  mass_kg: 0.0794
  com_xyz_m: [-0.000503, 0.009506, -0.025995]
  inertia_diag_kgm2: [2.994e-05, 7.407e-05, 0.0001018]
  geoms: []
joints:
- name: r_shoulder_pitch
  parent: body
  child: r_shoulder
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, -0.082, 0.0]
  lower_deg: -180.0
  upper_deg: 180.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 1
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_shoulder_pitch
  parent: body
  child: l_shoulder
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.082, 0.0]
  lower_deg: -180.0
  upper_deg: 180.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 2
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_shoulder_roll
  parent: r_shoulder
  child: r_upper_arm
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.016]
  lower_deg: -180.0
  upper_deg: 30.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 3
  servo_direction: -1
  servo_offset_deg: -45.0
- name: l_shoulder_roll
  parent: l_shoulder
  child: l_upper_arm
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.016]
  lower_deg: -30.0
  upper_deg: 180.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 4
  servo_direction: -1
  servo_offset_deg: 45.0
- name: r_elbow
  parent: r_upper_arm
  child: r_forearm
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.06]
  lower_deg: -160.0
  upper_deg: 5.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 5
  servo_direction: -1
  servo_offset_deg: -90.0
- name: l_elbow
  parent: l_upper_arm
  child: l_forearm
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.06]
  lower_deg: -160.0
  upper_deg: 5.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 6
  servo_direction: 1
  servo_offset_deg: -90.0
- name: r_hip_yaw
  parent: body
  child: r_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, -0.037, -0.1222]
  lower_deg: -53.0
  upper_deg: 123.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 7
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_hip_yaw
  parent: body
  child: l_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.037, -0.1222]
  lower_deg: -123.0
  upper_deg: 53.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 8
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_hip_roll
  parent: r_hip_yaw_link
  child: r_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -59.0
  upper_deg: 45.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 9
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_hip_roll
  parent: l_hip_yaw_link
  child: l_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -45.0
  upper_deg: 59.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 10
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_hip_pitch
  parent: r_hip_roll_link
  child: r_thigh
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -100.0
  upper_deg: 34.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 11
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_hip_pitch
  parent: l_hip_roll_link
  child: l_thigh
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -100.0
  upper_deg: 34.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 12
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_knee
  parent: r_thigh
  child: r_shank
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.093]
  lower_deg: -6.0
  upper_deg: 130.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 13
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_knee
  parent: l_thigh
  child: l_shank
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.093]
  lower_deg: -6.0
  upper_deg: 130.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 14
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_ankle_pitch
  parent: r_shank
  child: r_ankle_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.093]
  lower_deg: -80.0
  upper_deg: 72.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 15
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_ankle_pitch
  parent: l_shank
  child: l_ankle_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.093]
  lower_deg: -80.0
  upper_deg: 72.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 16
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_ankle_roll
  parent: r_ankle_link
  child: r_foot
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -44.0
  upper_deg: 63.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 17
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_ankle_roll
  parent: l_ankle_link
  child: l_foot
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -63.0
  upper_deg: 44.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 18
  servo_direction: 1
  servo_offset_deg: 0.0
- name: head_pan
  parent: body
  child: neck
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.0, 0.051]
  lower_deg: -90.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 19
  servo_direction: 1
  servo_offset_deg: 0.0
- name: head_tilt
  parent: neck
  child: head
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -55.0
  upper_deg: 25.0
  servo:
    max_torque_nm: 2.5
    max_velocity_rad_s: 5.76
    kp_per_s: 15.0
    kd: 1.0
  servo_id: 20
  servo_direction: -1
  servo_offset_deg: 0.0
feet:
- part: l_foot
  link: l_foot
  sole_size_m: [0.105, 0.066, 0.013]
  sole_xyz_m: [0.0, 0.005, -0.027]
- part: r_foot
  link: r_foot
  sole_size_m: [0.105, 0.066, 0.013]
  sole_xyz_m: [0.0, -0.005, -0.027]
# The hands are the forearms' ends (issue 15 item 3): the forearm box of the Webots DARwIn-OP
# model (Cyberbotics with Robotis, projects/robots/robotis/darwin-op/protos/Darwin-op.proto,
# ArmLowerL/R boundingObject: Box 0.027 x 0.113 x 0.036 m at (+-0.0075, -0.073, -0.016) in its
# y-up frame, i.e. 36 mm along x (sagittal with the arm hanging) x 27 mm across, its end face
# 129.5 mm below the elbow axis and 7.5 mm outboard; docs/robots.md), whose end gives each
# hand a 36 x 27 mm face (in the held handstand each hand stands on one 36 mm edge of it, the
# forearm ~10 deg from vertical). The 13.5 mm sphere touches that face from inside and lies
# wholly within the box, so the box always reaches the floor first: the sphere is the hand
# point (the hand balance's and the statics' reference), not a contact of its own. It is kept
# as a collision shape because removing it was not checked against the stored runs (a
# contact-generation change could move them). Until issue 15 the hands were 15 mm spheres
# 114 mm below the elbow (tip 129 mm), which touch at a point: no handstand on two points
# (docs/paper2.md, "Handstand page").
hands:
- part: l_hand
  link: l_forearm
  radius_m: 0.0135
  xyz_m: [0.0, 0.0075, -0.116]
- part: r_hand
  link: r_forearm
  radius_m: 0.0135
  xyz_m: [0.0, -0.0075, -0.116]
