# ROBOTIS OP3 (issue 18: a third robot). 20 Dynamixel XM430-W350 servos, ROBOTIS' own joint and
# link names, joints in ROBOTIS ID order 1..20 (op3_manager/config/OP3.robot).
# Sources (commits in docs/robots.md, "ROBOTIS OP3"): ROBOTIS' op3_description URDF
# (ROBOTIS-GIT/ROBOTIS-OP3-Common): joint origins (hip-yaw line +-35 mm, hip axis 28.5 mm below
# the body origin, thigh 110.15 mm, shank 110 mm, shoulders at +-60 mm and 111 mm up, upper arm
# 90.4 mm, neck 136.5 mm up), every link's mass, COM and inertia (the CAD table; products of
# inertia dropped), box geoms from the bounding boxes of its meshes. Links, COMs, inertias and
# geoms are exactly the output of `python -m locomo.robots.op3.robotis_urdf`, which converts the
# URDF's frames into these (tests/robots/test_op3_robotis_urdf.py).
# Published figures (e-manual, OP3 introduction): height about 510 mm (model: 511 mm, sole to
# head top), weight about 3.5 kg without skin (model: 3.147 kg, ROBOTIS' CAD; the battery, a
# 3-cell 3300 mAh LiPo, and cables are not in it: docs/robots.md).
# XM430-W350 (e-manual, 12 V): 4.1 N m stall torque, 46 rev/min = 4.82 rad/s no-load speed.
# kp_per_s = 22.2 1/s is ROBOTIS' OP3 Position P Gain 800 (op3_manager/config/dxl_init_OP3.yaml):
# KPP = 800/128 PWM units per pulse of error, so full PWM (885) at 141.6 pulses = 12.4 deg of
# error -> 4.82 rad/s / 0.217 rad (the same mapping as DARwIn-OP's MX-28 P gain 32 -> 15 1/s).
# Joint angles follow the project convention (pitch about +y: hip flexion < 0, knee flexion > 0),
# zero = standing straight with the arms hanging down. ROBOTIS' joint angle (URDF axes, zero at
# position value 2048, as its action module converts them) maps to it as
#   angle_deg = servo_direction * (value - 2048) * 360 / 4096 + servo_offset_deg
# servo_direction is the sign of ROBOTIS' URDF axis along ours; the URDF's zero has the arms
# stretched out sideways, so the shoulder roll offsets are -90 (right) / +90 (left) deg. The
# elbows turn about x (a roll joint: the forearm swings inward, right elbow flexion > 0, left
# < 0), as on the real OP3. Joint limits: `python -m locomo.robots.op3.limits` (ROBOTIS' IK
# limits of op3_kinematics_dynamics, widened to the targets of ROBOTIS' stock motion file for the
# real robot, mirror-symmetric; ROBOTIS publishes no mechanical limits: docs/robots.md).
defaults:
  - /schema/robot/robot@_here_
name: op3
trunk_link: body_link
control_dt_s: 0.008
total_mass_kg: 3.5
standing_height_m: 0.51
# ROBOTIS' Gazebo model puts the IMU at the body_link origin (robotis_op3.gazebo.xacro).
imu_xyz_m: [0.0, 0.0, 0.0]
# Joint roles (locomo.robots.roles): role -> ROBOTIS joint name. Motion code finds joints only
# through these (the elbows are roll joints on the OP3, still the arms' elbow role).
joint_roles:
  l_hip_yaw: l_hip_yaw
  l_hip_roll: l_hip_roll
  l_hip_pitch: l_hip_pitch
  l_knee: l_knee
  l_ankle_pitch: l_ank_pitch
  l_ankle_roll: l_ank_roll
  l_shoulder_pitch: l_sho_pitch
  l_shoulder_roll: l_sho_roll
  l_elbow: l_el
  r_hip_yaw: r_hip_yaw
  r_hip_roll: r_hip_roll
  r_hip_pitch: r_hip_pitch
  r_knee: r_knee
  r_ankle_pitch: r_ank_pitch
  r_ankle_roll: r_ank_roll
  r_shoulder_pitch: r_sho_pitch
  r_shoulder_roll: r_sho_roll
  r_elbow: r_el
  head_pan: head_pan
  head_tilt: head_tilt
# Perturbations (locomo.sim.perturb): every link's mass and inertia, and every servo's torque
# limit (not its damping), times these factors; 1.0 = the model as described here.
mass_scale: 1.0
torque_scale: 1.0
# Servo model (locomo.sim.servos): velocity (every result so far) or torque (the DC-motor law
# of docs/robots.md, "The MX-28 torque model", with this robot's servo limits).
servo_model: velocity
links:
- name: body_link
  mass_kg: 1.34928
  com_xyz_m: [-0.01501, 0.00013, 0.06582]
  inertia_diag_kgm2: [0.00340499, 0.00296939, 0.00317331]
  geoms:
  - shape: box
    size_m: [0.09, 0.12, 0.135]
    xyz_m: [-0.015, 0.0, 0.0625]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_sho_pitch_link
  mass_kg: 0.01176
  com_xyz_m: [0.0, -0.00823, -0.00233]
  inertia_diag_kgm2: [1.65e-06, 3.87e-06, 3.97e-06]
  geoms:
  - shape: box
    size_m: [0.042, 0.031, 0.0325]
    xyz_m: [0.0, -0.0155, -0.00375]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_sho_roll_link
  mass_kg: 0.17758
  com_xyz_m: [-0.01844, -0.00028, -0.04514]
  inertia_diag_kgm2: [0.00022804, 0.00023474, 3.042e-05]
  geoms:
  - shape: box
    size_m: [0.0424, 0.0302, 0.113]
    xyz_m: [-0.0168, -0.0007, -0.0452]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_el_link
  mass_kg: 0.04127
  com_xyz_m: [-0.019, -0.0038, -0.07033]
  inertia_diag_kgm2: [6.196e-05, 6.854e-05, 1.231e-05]
  geoms:
  - shape: box
    size_m: [0.042, 0.03, 0.149]
    xyz_m: [-0.019, 0.0, -0.072]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_sho_pitch_link
  mass_kg: 0.01176
  com_xyz_m: [0.0, 0.00823, -0.00233]
  inertia_diag_kgm2: [1.65e-06, 3.87e-06, 3.97e-06]
  geoms:
  - shape: box
    size_m: [0.042, 0.031, 0.0325]
    xyz_m: [0.0, 0.0155, -0.00375]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_sho_roll_link
  mass_kg: 0.17758
  com_xyz_m: [-0.01844, 0.00028, -0.04514]
  inertia_diag_kgm2: [0.00022804, 0.00023474, 3.042e-05]
  geoms:
  - shape: box
    size_m: [0.0424, 0.0302, 0.113]
    xyz_m: [-0.0168, 0.0007, -0.0452]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_el_link
  mass_kg: 0.04127
  com_xyz_m: [-0.019, 0.0038, -0.07033]
  inertia_diag_kgm2: [6.196e-05, 6.854e-05, 1.231e-05]
  geoms:
  - shape: box
    size_m: [0.042, 0.03, 0.149]
    xyz_m: [-0.019, 0.0, -0.072]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_hip_yaw_link
  mass_kg: 0.01181
  com_xyz_m: [-0.00157, 0.0, 0.02076]
  inertia_diag_kgm2: [1.51e-06, 4.3e-06, 4.12e-06]
  geoms:
  - shape: box
    size_m: [0.045, 0.025, 0.031]
    xyz_m: [-0.0015, 0.0, 0.013]
    rgba: [0.35, 0.35, 0.38, 1.0]
    collision: false
- name: r_hip_roll_link
  mass_kg: 0.17886
  com_xyz_m: [-0.02012, -0.00028, -0.01214]
  inertia_diag_kgm2: [4.661e-05, 0.00012523, 0.00010857]
  geoms:
  - shape: box
    size_m: [0.065, 0.035, 0.045]
    xyz_m: [-0.02012, -0.00028, -0.01214]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_hip_pitch_link
  mass_kg: 0.11543
  com_xyz_m: [0.00069, 1.0e-05, -0.08408]
  inertia_diag_kgm2: [0.00010499, 9.613e-05, 2.493e-05]
  geoms:
  - shape: box
    size_m: [0.0309, 0.0464, 0.1239]
    xyz_m: [0.00055, -0.0002, -0.05945]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_knee_link
  mass_kg: 0.04015
  com_xyz_m: [0.0001, 0.00251, -0.055]
  inertia_diag_kgm2: [3.715e-05, 2.751e-05, 1.511e-05]
  geoms:
  - shape: box
    size_m: [0.03, 0.044, 0.115]
    xyz_m: [0.0001, 0.001, -0.055]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: r_ank_pitch_link
  mass_kg: 0.17886
  com_xyz_m: [-0.02012, -0.00028, 0.01214]
  inertia_diag_kgm2: [4.661e-05, 0.00012523, 0.00010857]
  geoms:
  - shape: box
    size_m: [0.065, 0.035, 0.045]
    xyz_m: [-0.02012, -0.00028, 0.01214]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: r_ank_roll_link
  mass_kg: 0.06934
  com_xyz_m: [-0.00027, -0.01037, -0.0276]
  inertia_diag_kgm2: [4.034e-05, 7.874e-05, 0.00011579]
  geoms: []
- name: l_hip_yaw_link
  mass_kg: 0.01181
  com_xyz_m: [-0.00157, 0.0, 0.02076]
  inertia_diag_kgm2: [1.51e-06, 4.3e-06, 4.12e-06]
  geoms:
  - shape: box
    size_m: [0.045, 0.025, 0.031]
    xyz_m: [-0.0015, 0.0, 0.013]
    rgba: [0.35, 0.35, 0.38, 1.0]
    collision: false
- name: l_hip_roll_link
  mass_kg: 0.17886
  com_xyz_m: [-0.02012, 0.00028, -0.01214]
  inertia_diag_kgm2: [4.661e-05, 0.00012523, 0.00010857]
  geoms:
  - shape: box
    size_m: [0.065, 0.035, 0.045]
    xyz_m: [-0.02012, 0.00028, -0.01214]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_hip_pitch_link
  mass_kg: 0.11543
  com_xyz_m: [0.00069, -1.0e-05, -0.08408]
  inertia_diag_kgm2: [0.00010499, 9.613e-05, 2.493e-05]
  geoms:
  - shape: box
    size_m: [0.0309, 0.0464, 0.1239]
    xyz_m: [0.00055, 0.0002, -0.05945]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_knee_link
  mass_kg: 0.04015
  com_xyz_m: [0.0001, -0.00251, -0.055]
  inertia_diag_kgm2: [3.715e-05, 2.751e-05, 1.511e-05]
  geoms:
  - shape: box
    size_m: [0.03, 0.044, 0.115]
    xyz_m: [0.0001, -0.001, -0.055]
    rgba: [0.75, 0.75, 0.78, 1.0]
- name: l_ank_pitch_link
  mass_kg: 0.17886
  com_xyz_m: [-0.02012, 0.00028, 0.01214]
  inertia_diag_kgm2: [4.661e-05, 0.00012523, 0.00010857]
  geoms:
  - shape: box
    size_m: [0.065, 0.035, 0.045]
    xyz_m: [-0.02012, 0.00028, 0.01214]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: l_ank_roll_link
  mass_kg: 0.06934
  com_xyz_m: [-0.00027, 0.01037, -0.0276]
  inertia_diag_kgm2: [4.034e-05, 7.874e-05, 0.00011579]
  geoms: []
- name: head_pan_link
  mass_kg: 0.01176
  com_xyz_m: [0.00233, 0.0, 0.00823]
  inertia_diag_kgm2: [3.97e-06, 1.65e-06, 3.87e-06]
  geoms:
  - shape: box
    size_m: [0.0325, 0.042, 0.031]
    xyz_m: [0.00375, 0.0, 0.0155]
    rgba: [0.35, 0.35, 0.38, 1.0]
- name: head_tilt_link
  mass_kg: 0.13631
  com_xyz_m: [0.0023, 0.00037, 0.0277]
  inertia_diag_kgm2: [0.00010612, 8.721e-05, 4.529e-05]
  geoms:
  - shape: box
    size_m: [0.0445, 0.094, 0.0781]
    xyz_m: [0.00595, 0.0, 0.02775]
    rgba: [0.75, 0.75, 0.78, 1.0]
joints:
- name: r_sho_pitch
  parent: body_link
  child: r_sho_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [-0.001, -0.06, 0.111]
  lower_deg: -162.0
  upper_deg: 137.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 1
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_sho_pitch
  parent: body_link
  child: l_sho_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [-0.001, 0.06, 0.111]
  lower_deg: -162.0
  upper_deg: 137.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 2
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_sho_roll
  parent: r_sho_pitch_link
  child: r_sho_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.019, -0.0285, -0.01]
  lower_deg: -195.0
  upper_deg: 0.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 3
  servo_direction: -1
  servo_offset_deg: -90.0
- name: l_sho_roll
  parent: l_sho_pitch_link
  child: l_sho_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.019, 0.0285, -0.01]
  lower_deg: 0.0
  upper_deg: 195.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 4
  servo_direction: -1
  servo_offset_deg: 90.0
- name: r_el
  parent: r_sho_roll_link
  child: r_el_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0001, -0.0904]
  lower_deg: -90.0
  upper_deg: 148.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 5
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_el
  parent: l_sho_roll_link
  child: l_el_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, -0.0001, -0.0904]
  lower_deg: -148.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 6
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_hip_yaw
  parent: body_link
  child: r_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, -0.035, -0.0285]
  lower_deg: -81.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 7
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_hip_yaw
  parent: body_link
  child: l_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.035, -0.0285]
  lower_deg: -81.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 8
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_hip_roll
  parent: r_hip_yaw_link
  child: r_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -54.0
  upper_deg: 54.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 9
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_hip_roll
  parent: l_hip_yaw_link
  child: l_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -54.0
  upper_deg: 54.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 10
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_hip_pitch
  parent: r_hip_roll_link
  child: r_hip_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -112.0
  upper_deg: 72.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 11
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_hip_pitch
  parent: l_hip_roll_link
  child: l_hip_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -112.0
  upper_deg: 72.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 12
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_knee
  parent: r_hip_pitch_link
  child: r_knee_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.11015]
  lower_deg: -18.0
  upper_deg: 143.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 13
  servo_direction: -1
  servo_offset_deg: 0.0
- name: l_knee
  parent: l_hip_pitch_link
  child: l_knee_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.11015]
  lower_deg: -18.0
  upper_deg: 143.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 14
  servo_direction: 1
  servo_offset_deg: 0.0
- name: r_ank_pitch
  parent: r_knee_link
  child: r_ank_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.11]
  lower_deg: -104.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 15
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_ank_pitch
  parent: l_knee_link
  child: l_ank_pitch_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.11]
  lower_deg: -104.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 16
  servo_direction: -1
  servo_offset_deg: 0.0
- name: r_ank_roll
  parent: r_ank_pitch_link
  child: r_ank_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -81.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 17
  servo_direction: 1
  servo_offset_deg: 0.0
- name: l_ank_roll
  parent: l_ank_pitch_link
  child: l_ank_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -81.0
  upper_deg: 81.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 18
  servo_direction: 1
  servo_offset_deg: 0.0
- name: head_pan
  parent: body_link
  child: head_pan_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [-0.001, 0.0, 0.1365]
  lower_deg: -90.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 19
  servo_direction: 1
  servo_offset_deg: 0.0
- name: head_tilt
  parent: head_pan_link
  child: head_tilt_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.01, 0.0, 0.0285]
  lower_deg: -90.0
  upper_deg: 117.0
  servo:
    max_torque_nm: 4.1
    max_velocity_rad_s: 4.82
    kp_per_s: 22.2
    kd: 1.0
  servo_id: 20
  servo_direction: -1
  servo_offset_deg: 0.0
# Soles: ROBOTIS' foot mesh (rl6/ll6.stl) is 127 x 80 mm, centred under the ankle, 12.5 mm
# outboard; its bottom is 30.5 mm below the ankle axis (also op3_kinematics_dynamics' leg end).
# The 10 mm sole thickness is assumed. Hands: 15 mm spheres (radius assumed) inside the end of
# the forearm mesh (ra3/la3.stl, 146.5 mm below the elbow axis, 19 mm behind it).
feet:
- part: l_foot
  link: l_ank_roll_link
  sole_size_m: [0.127, 0.08, 0.01]
  sole_xyz_m: [0.0, 0.0125, -0.0255]
- part: r_foot
  link: r_ank_roll_link
  sole_size_m: [0.127, 0.08, 0.01]
  sole_xyz_m: [0.0, -0.0125, -0.0255]
hands:
- part: l_hand
  link: l_el_link
  radius_m: 0.015
  xyz_m: [-0.019, 0.0, -0.1315]
- part: r_hand
  link: r_el_link
  radius_m: 0.015
  xyz_m: [-0.019, 0.0, -0.1315]
