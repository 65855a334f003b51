# Fujitsu HOAP-1 (paper 1). 20 DOF: 6 per leg, 4 per arm. SI units unless a key says _deg.
# Source: /work/shared/reference/robots.md -- no official link table is public; lengths, masses and
# joint ranges are the third-party model quoted there: ankle axis to sole 40 mm, shank 100, thigh 97,
# hip lateral offset +-39, hip axis 237 above the sole, upper arm 115, forearm 72 (+ hand sphere);
# trunk 2.3674 kg, upper arm 0.314, forearm 0.121, thigh 0.717, shank 0.286, foot 0.321 (sum 5.885).
# Choices of ours (not published), see docs/robots.md:
#  - servo-less intermediate links (hip yaw/roll, ankle, shoulder, arm yaw) take their mass from the
#    neighbouring published link (thigh 0.717 = 0.05 + 0.10 + 0.567; foot 0.321 = 0.05 + 0.271;
#    upper arm 0.314 = 0.03 + 0.20 + 0.084), so link sums stay the published ones;
#  - box shapes and box inertias; foot sole 100 x 60 mm (robots.md's guess), ankle 10 mm behind its centre;
#  - trunk COM (17.6, 0, 81.5) mm from the hip-axis midpoint, calibrated so that the upright standing
#    posture has COM_z = 0.237 m and COM_x = 0.008 m (paper 1's GP_F);
#  - servo torque/speed/gain (HOAP-1's are not published): legs 4 N m, arms 2 N m, 5 rad/s.
# Joint signs: all pitch joints turn about +y (hip flexion < 0, knee flexion > 0, ankle
# dorsiflexion < 0); roll about +x, yaw about +z (left-side abduction/outward rotation > 0).
defaults:
  - /schema/robot/robot@_here_
name: hoap1
trunk_link: trunk
control_dt_s: 0.004
total_mass_kg: 5.8
standing_height_m: 0.48
imu_xyz_m: [0.0, 0.0, 0.1]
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
# Perturbations (locomo.sim.perturb): every link's mass and inertia, and every servo's torque
# limit (not its damping), times these factors; 1.0 = the model as described here.
mass_scale: 1.0
torque_scale: 1.0
# Servo model (locomo.sim.servos): velocity (every result so far) or torque (the DC-motor law
# of docs/robots.md, "The MX-28 torque model", with this robot's servo limits).
servo_model: velocity
links:
- name: trunk
  mass_kg: 2.3674
  com_xyz_m: [0.0176, 0.0, 0.0815]
  inertia_diag_kgm2: [0.01861, 0.01577, 0.006037]
  geoms:
  - shape: box
    size_m: [0.09, 0.13, 0.075]
    xyz_m: [0.0, 0.0, 0.0075]
    rgba: [0.25, 0.35, 0.7, 1.0]
  - shape: box
    size_m: [0.09, 0.15, 0.135]
    xyz_m: [0.0, 0.0, 0.1125]
    rgba: [0.92, 0.92, 0.95, 1.0]
  - shape: box
    size_m: [0.07, 0.07, 0.063]
    xyz_m: [0.0, 0.0, 0.2115]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: r_hip_yaw_link
  mass_kg: 0.05
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [7.5e-06, 7.5e-06, 7.5e-06]
  geoms: []
- name: r_hip_roll_link
  mass_kg: 0.1
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [2.667e-05, 2.667e-05, 2.667e-05]
  geoms: []
- name: r_thigh
  mass_kg: 0.567
  com_xyz_m: [0.0, 0.0, -0.045]
  inertia_diag_kgm2: [0.0005627, 0.0005627, 0.0002363]
  geoms:
  - shape: box
    size_m: [0.05, 0.05, 0.097]
    xyz_m: [0.0, 0.0, -0.0485]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: r_shank
  mass_kg: 0.286
  com_xyz_m: [0.0, 0.0, -0.05]
  inertia_diag_kgm2: [0.0002866, 0.0002866, 9.652e-05]
  geoms:
  - shape: box
    size_m: [0.045, 0.045, 0.1]
    xyz_m: [0.0, 0.0, -0.05]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: r_ankle_link
  mass_kg: 0.05
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [7.5e-06, 7.5e-06, 7.5e-06]
  geoms: []
- name: r_foot
  mass_kg: 0.271
  com_xyz_m: [0.01, 0.0, -0.025]
  inertia_diag_kgm2: [0.0001174, 0.000262, 0.0003071]
  geoms:
  - shape: box
    size_m: [0.05, 0.045, 0.022]
    xyz_m: [0.0, 0.0, -0.009]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: r_shoulder
  mass_kg: 0.03
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [4.5e-06, 4.5e-06, 4.5e-06]
  geoms: []
- name: r_upper_arm
  mass_kg: 0.2
  com_xyz_m: [0.0, 0.0, -0.025]
  inertia_diag_kgm2: [6.833e-05, 6.833e-05, 5.333e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.04, 0.05]
    xyz_m: [0.0, 0.0, -0.025]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: r_arm_yaw_link
  mass_kg: 0.084
  com_xyz_m: [0.0, 0.0, -0.0325]
  inertia_diag_kgm2: [4.078e-05, 4.078e-05, 2.24e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.04, 0.065]
    xyz_m: [0.0, 0.0, -0.0325]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: r_forearm
  mass_kg: 0.121
  com_xyz_m: [0.0, 0.0, -0.04]
  inertia_diag_kgm2: [7.214e-05, 7.214e-05, 2.47e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.06]
    xyz_m: [0.0, 0.0, -0.03]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: l_hip_yaw_link
  mass_kg: 0.05
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [7.5e-06, 7.5e-06, 7.5e-06]
  geoms: []
- name: l_hip_roll_link
  mass_kg: 0.1
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [2.667e-05, 2.667e-05, 2.667e-05]
  geoms: []
- name: l_thigh
  mass_kg: 0.567
  com_xyz_m: [0.0, 0.0, -0.045]
  inertia_diag_kgm2: [0.0005627, 0.0005627, 0.0002363]
  geoms:
  - shape: box
    size_m: [0.05, 0.05, 0.097]
    xyz_m: [0.0, 0.0, -0.0485]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: l_shank
  mass_kg: 0.286
  com_xyz_m: [0.0, 0.0, -0.05]
  inertia_diag_kgm2: [0.0002866, 0.0002866, 9.652e-05]
  geoms:
  - shape: box
    size_m: [0.045, 0.045, 0.1]
    xyz_m: [0.0, 0.0, -0.05]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: l_ankle_link
  mass_kg: 0.05
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [7.5e-06, 7.5e-06, 7.5e-06]
  geoms: []
- name: l_foot
  mass_kg: 0.271
  com_xyz_m: [0.01, 0.0, -0.025]
  inertia_diag_kgm2: [0.0001174, 0.000262, 0.0003071]
  geoms:
  - shape: box
    size_m: [0.05, 0.045, 0.022]
    xyz_m: [0.0, 0.0, -0.009]
    rgba: [0.55, 0.55, 0.6, 1.0]
- name: l_shoulder
  mass_kg: 0.03
  com_xyz_m: [0.0, 0.0, 0.0]
  inertia_diag_kgm2: [4.5e-06, 4.5e-06, 4.5e-06]
  geoms: []
- name: l_upper_arm
  mass_kg: 0.2
  com_xyz_m: [0.0, 0.0, -0.025]
  inertia_diag_kgm2: [6.833e-05, 6.833e-05, 5.333e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.04, 0.05]
    xyz_m: [0.0, 0.0, -0.025]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: l_arm_yaw_link
  mass_kg: 0.084
  com_xyz_m: [0.0, 0.0, -0.0325]
  inertia_diag_kgm2: [4.078e-05, 4.078e-05, 2.24e-05]
  geoms:
  - shape: box
    size_m: [0.04, 0.04, 0.065]
    xyz_m: [0.0, 0.0, -0.0325]
    rgba: [0.92, 0.92, 0.95, 1.0]
- name: l_forearm
  mass_kg: 0.121
  com_xyz_m: [0.0, 0.0, -0.04]
  inertia_diag_kgm2: [7.214e-05, 7.214e-05, 2.47e-05]
  geoms:
  - shape: box
    size_m: [0.035, 0.035, 0.06]
    xyz_m: [0.0, 0.0, -0.03]
    rgba: [0.92, 0.92, 0.95, 1.0]
joints:
- name: r_hip_yaw
  parent: trunk
  child: r_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, -0.039, 0.0]
  lower_deg: -90.0
  upper_deg: 30.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_hip_yaw
  parent: trunk
  child: l_hip_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.039, 0.0]
  lower_deg: -30.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_hip_roll
  parent: r_hip_yaw_link
  child: r_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -30.0
  upper_deg: 20.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_hip_roll
  parent: l_hip_yaw_link
  child: l_hip_roll_link
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -20.0
  upper_deg: 30.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_hip_pitch
  parent: r_hip_roll_link
  child: r_thigh
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -115.0
  upper_deg: 70.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_hip_pitch
  parent: l_hip_roll_link
  child: l_thigh
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -115.0
  upper_deg: 70.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_knee
  parent: r_thigh
  child: r_shank
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.097]
  lower_deg: 0.0
  upper_deg: 120.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_knee
  parent: l_thigh
  child: l_shank
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.097]
  lower_deg: 0.0
  upper_deg: 120.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_ankle_pitch
  parent: r_shank
  child: r_ankle_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.1]
  lower_deg: -60.0
  upper_deg: 60.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_ankle_pitch
  parent: l_shank
  child: l_ankle_link
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.1]
  lower_deg: -60.0
  upper_deg: 60.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_ankle_roll
  parent: r_ankle_link
  child: r_foot
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -18.0
  upper_deg: 18.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_ankle_roll
  parent: l_ankle_link
  child: l_foot
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -18.0
  upper_deg: 18.0
  servo:
    max_torque_nm: 4.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_shoulder_pitch
  parent: trunk
  child: r_shoulder
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, -0.1, 0.165]
  lower_deg: -90.0
  upper_deg: 150.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_shoulder_pitch
  parent: trunk
  child: l_shoulder
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.1, 0.165]
  lower_deg: -90.0
  upper_deg: 150.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_shoulder_roll
  parent: r_shoulder
  child: r_upper_arm
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: -95.0
  upper_deg: 0.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_shoulder_roll
  parent: l_shoulder
  child: l_upper_arm
  axis: [1.0, 0.0, 0.0]
  origin_xyz_m: [0.0, 0.0, 0.0]
  lower_deg: 0.0
  upper_deg: 95.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_upper_arm_yaw
  parent: r_upper_arm
  child: r_arm_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.0, -0.05]
  lower_deg: -90.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_upper_arm_yaw
  parent: l_upper_arm
  child: l_arm_yaw_link
  axis: [0.0, 0.0, 1.0]
  origin_xyz_m: [0.0, 0.0, -0.05]
  lower_deg: -90.0
  upper_deg: 90.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: r_elbow
  parent: r_arm_yaw_link
  child: r_forearm
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.065]
  lower_deg: -90.0
  upper_deg: 1.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
- name: l_elbow
  parent: l_arm_yaw_link
  child: l_forearm
  axis: [0.0, 1.0, 0.0]
  origin_xyz_m: [0.0, 0.0, -0.065]
  lower_deg: -90.0
  upper_deg: 1.0
  servo:
    max_torque_nm: 2.0
    max_velocity_rad_s: 5.0
    kp_per_s: 40.0
    kd: 1.0
feet:
- part: l_foot
  link: l_foot
  sole_size_m: [0.1, 0.06, 0.02]
  sole_xyz_m: [0.01, 0.0, -0.03]
- part: r_foot
  link: r_foot
  sole_size_m: [0.1, 0.06, 0.02]
  sole_xyz_m: [0.01, 0.0, -0.03]
hands:
- part: l_hand
  link: l_forearm
  radius_m: 0.017
  xyz_m: [0.0, 0.0, -0.06]
- part: r_hand
  link: r_forearm
  radius_m: 0.017
  xyz_m: [0.0, 0.0, -0.06]
