robot:
  name: hoap1
  trunk_link: trunk
  control_dt_s: 0.004
  total_mass_kg: 5.8
  standing_height_m: 0.48
  links:
  - name: trunk
    mass_kg: 2.3674
    com_xyz_m:
    - 0.0176
    - 0.0
    - 0.0815
    inertia_diag_kgm2:
    - 0.01861
    - 0.01577
    - 0.006037
    geoms:
    - shape: box
      size_m:
      - 0.09
      - 0.13
      - 0.075
      xyz_m:
      - 0.0
      - 0.0
      - 0.0075
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.25
      - 0.35
      - 0.7
      - 1.0
      collision: true
    - shape: box
      size_m:
      - 0.09
      - 0.15
      - 0.135
      xyz_m:
      - 0.0
      - 0.0
      - 0.1125
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
    - shape: box
      size_m:
      - 0.07
      - 0.07
      - 0.063
      xyz_m:
      - 0.0
      - 0.0
      - 0.2115
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: r_hip_yaw_link
    mass_kg: 0.05
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 7.5e-06
    - 7.5e-06
    - 7.5e-06
    geoms: []
  - name: r_hip_roll_link
    mass_kg: 0.1
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 2.667e-05
    - 2.667e-05
    - 2.667e-05
    geoms: []
  - name: r_thigh
    mass_kg: 0.567
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.045
    inertia_diag_kgm2:
    - 0.0005627
    - 0.0005627
    - 0.0002363
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.05
      - 0.097
      xyz_m:
      - 0.0
      - 0.0
      - -0.0485
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: r_shank
    mass_kg: 0.286
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.05
    inertia_diag_kgm2:
    - 0.0002866
    - 0.0002866
    - 9.652e-05
    geoms:
    - shape: box
      size_m:
      - 0.045
      - 0.045
      - 0.1
      xyz_m:
      - 0.0
      - 0.0
      - -0.05
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: r_ankle_link
    mass_kg: 0.05
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 7.5e-06
    - 7.5e-06
    - 7.5e-06
    geoms: []
  - name: r_foot
    mass_kg: 0.271
    com_xyz_m:
    - 0.01
    - 0.0
    - -0.025
    inertia_diag_kgm2:
    - 0.0001174
    - 0.000262
    - 0.0003071
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.045
      - 0.022
      xyz_m:
      - 0.0
      - 0.0
      - -0.009
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: r_shoulder
    mass_kg: 0.03
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 4.5e-06
    - 4.5e-06
    - 4.5e-06
    geoms: []
  - name: r_upper_arm
    mass_kg: 0.2
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.025
    inertia_diag_kgm2:
    - 6.833e-05
    - 6.833e-05
    - 5.333e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.04
      - 0.05
      xyz_m:
      - 0.0
      - 0.0
      - -0.025
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: r_arm_yaw_link
    mass_kg: 0.084
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.0325
    inertia_diag_kgm2:
    - 4.078e-05
    - 4.078e-05
    - 2.24e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.04
      - 0.065
      xyz_m:
      - 0.0
      - 0.0
      - -0.0325
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: r_forearm
    mass_kg: 0.121
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.04
    inertia_diag_kgm2:
    - 7.214e-05
    - 7.214e-05
    - 2.47e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.06
      xyz_m:
      - 0.0
      - 0.0
      - -0.03
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: l_hip_yaw_link
    mass_kg: 0.05
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 7.5e-06
    - 7.5e-06
    - 7.5e-06
    geoms: []
  - name: l_hip_roll_link
    mass_kg: 0.1
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 2.667e-05
    - 2.667e-05
    - 2.667e-05
    geoms: []
  - name: l_thigh
    mass_kg: 0.567
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.045
    inertia_diag_kgm2:
    - 0.0005627
    - 0.0005627
    - 0.0002363
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.05
      - 0.097
      xyz_m:
      - 0.0
      - 0.0
      - -0.0485
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: l_shank
    mass_kg: 0.286
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.05
    inertia_diag_kgm2:
    - 0.0002866
    - 0.0002866
    - 9.652e-05
    geoms:
    - shape: box
      size_m:
      - 0.045
      - 0.045
      - 0.1
      xyz_m:
      - 0.0
      - 0.0
      - -0.05
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: l_ankle_link
    mass_kg: 0.05
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 7.5e-06
    - 7.5e-06
    - 7.5e-06
    geoms: []
  - name: l_foot
    mass_kg: 0.271
    com_xyz_m:
    - 0.01
    - 0.0
    - -0.025
    inertia_diag_kgm2:
    - 0.0001174
    - 0.000262
    - 0.0003071
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.045
      - 0.022
      xyz_m:
      - 0.0
      - 0.0
      - -0.009
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.55
      - 0.55
      - 0.6
      - 1.0
      collision: true
  - name: l_shoulder
    mass_kg: 0.03
    com_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    inertia_diag_kgm2:
    - 4.5e-06
    - 4.5e-06
    - 4.5e-06
    geoms: []
  - name: l_upper_arm
    mass_kg: 0.2
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.025
    inertia_diag_kgm2:
    - 6.833e-05
    - 6.833e-05
    - 5.333e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.04
      - 0.05
      xyz_m:
      - 0.0
      - 0.0
      - -0.025
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: l_arm_yaw_link
    mass_kg: 0.084
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.0325
    inertia_diag_kgm2:
    - 4.078e-05
    - 4.078e-05
    - 2.24e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.04
      - 0.065
      xyz_m:
      - 0.0
      - 0.0
      - -0.0325
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  - name: l_forearm
    mass_kg: 0.121
    com_xyz_m:
    - 0.0
    - 0.0
    - -0.04
    inertia_diag_kgm2:
    - 7.214e-05
    - 7.214e-05
    - 2.47e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.06
      xyz_m:
      - 0.0
      - 0.0
      - -0.03
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.92
      - 0.92
      - 0.95
      - 1.0
      collision: true
  joints:
  - name: r_hip_yaw
    parent: trunk
    child: r_hip_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - -0.039
    - 0.0
    lower_deg: -90.0
    upper_deg: 30.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_hip_yaw
    parent: trunk
    child: l_hip_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - 0.039
    - 0.0
    lower_deg: -30.0
    upper_deg: 90.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_hip_roll
    parent: r_hip_yaw_link
    child: r_hip_roll_link
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -30.0
    upper_deg: 20.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_hip_roll
    parent: l_hip_yaw_link
    child: l_hip_roll_link
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -20.0
    upper_deg: 30.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_hip_pitch
    parent: r_hip_roll_link
    child: r_thigh
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -115.0
    upper_deg: 70.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_hip_pitch
    parent: l_hip_roll_link
    child: l_thigh
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -115.0
    upper_deg: 70.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_knee
    parent: r_thigh
    child: r_shank
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.097
    lower_deg: 0.0
    upper_deg: 120.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_knee
    parent: l_thigh
    child: l_shank
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.097
    lower_deg: 0.0
    upper_deg: 120.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_ankle_pitch
    parent: r_shank
    child: r_ankle_link
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.1
    lower_deg: -60.0
    upper_deg: 60.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_ankle_pitch
    parent: l_shank
    child: l_ankle_link
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.1
    lower_deg: -60.0
    upper_deg: 60.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_ankle_roll
    parent: r_ankle_link
    child: r_foot
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -18.0
    upper_deg: 18.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_ankle_roll
    parent: l_ankle_link
    child: l_foot
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -18.0
    upper_deg: 18.0
    servo:
      max_torque_nm: 4.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_shoulder_pitch
    parent: trunk
    child: r_shoulder
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - -0.1
    - 0.165
    lower_deg: -90.0
    upper_deg: 150.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_shoulder_pitch
    parent: trunk
    child: l_shoulder
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.1
    - 0.165
    lower_deg: -90.0
    upper_deg: 150.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_shoulder_roll
    parent: r_shoulder
    child: r_upper_arm
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -95.0
    upper_deg: 0.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_shoulder_roll
    parent: l_shoulder
    child: l_upper_arm
    axis:
    - 1.0
    - 0.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: 0.0
    upper_deg: 95.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_upper_arm_yaw
    parent: r_upper_arm
    child: r_arm_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.05
    lower_deg: -90.0
    upper_deg: 90.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_upper_arm_yaw
    parent: l_upper_arm
    child: l_arm_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.05
    lower_deg: -90.0
    upper_deg: 90.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: r_elbow
    parent: r_arm_yaw_link
    child: r_forearm
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.065
    lower_deg: -90.0
    upper_deg: 1.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: l_elbow
    parent: l_arm_yaw_link
    child: l_forearm
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.065
    lower_deg: -90.0
    upper_deg: 1.0
    servo:
      max_torque_nm: 2.0
      max_velocity_rad_s: 5.0
      kp_per_s: 40.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: null
    servo_direction: 1
    servo_offset_deg: 0.0
  feet:
  - part: l_foot
    link: l_foot
    sole_size_m:
    - 0.1
    - 0.06
    - 0.02
    sole_xyz_m:
    - 0.01
    - 0.0
    - -0.03
  - part: r_foot
    link: r_foot
    sole_size_m:
    - 0.1
    - 0.06
    - 0.02
    sole_xyz_m:
    - 0.01
    - 0.0
    - -0.03
  hands:
  - part: l_hand
    link: l_forearm
    radius_m: 0.017
    xyz_m:
    - 0.0
    - 0.0
    - -0.06
  - part: r_hand
    link: r_forearm
    radius_m: 0.017
    xyz_m:
    - 0.0
    - 0.0
    - -0.06
  imu_xyz_m:
  - 0.0
  - 0.0
  - 0.1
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
  mass_scale: 1.0
  torque_scale: 1.0
env:
  name: chair
  chair_height_mm: 140.0
  slope_deg: -15.0
  friction: 0.8
  init_noise_deg: 0.0
  chair:
    present: true
    depth_mm: 160.0
    width_mm: 140.0
    front_edge_ahead_of_hip_mm: 15.0
    friction: 0.8
  physics:
    time_step_s: 0.002
    solver_iterations: 50
    gravity_mps2: 9.81
    settle_s: 0.5
train_env:
  name: chair
  chair_height_mm: ${oc.select:motion.training_chair_height_mm,120.0}
  slope_deg: 0.0
  friction: 0.8
  init_noise_deg: 0.0
  chair:
    present: true
    depth_mm: 160.0
    width_mm: 140.0
    front_edge_ahead_of_hip_mm: 15.0
    friction: 0.8
  physics:
    time_step_s: 0.002
    solver_iterations: 50
    gravity_mps2: 9.81
    settle_s: 0.5
motion:
  name: standup
  n_motions: 477
  duration_ms: 2000
  middle_at_ms: 1000
  settle_ms: 1000
  hip_pitch_deg:
  - -115.0
  - -95.0
  knee_deg:
  - 70.0
  - 120.0
  ankle_pitch_deg:
  - -45.0
  - 0.0
  hold_deg:
    l_shoulder_pitch: -60.0
    r_shoulder_pitch: -60.0
  training_chair_height_mm: 120.0
  success:
    upright_deg: 20.0
    hip_height_fraction: 0.85
    max_foot_slip_mm: 30.0
    fall_pitch_deg: 60.0
  early_stop: true
learner:
  name: c45
  confidence_factor: 0.25
  min_objects: 2
  unpruned: false
  slices:
    times_ms:
    - 400
    - 800
    - 1200
    - 1600
    - 2000
    attributes:
    - COM_x
    - COM_z
  guideposts:
    accuracy: laplace
    min_support: 10
    selection: joint
    narrow: unusable
search:
  name: dfs
  step_ms: 400
  library_levels: true
  step_deg: 15.0
  reach: 2
  library_moves: true
  retarget: lower_seat_relative
  retarget_slope: upright_trunk
  max_children: 6
  refine_steps: 3
  tries_per_node: 16
  node_budget: 400
  check: simulate
  skip_unmet: true
  skip_after: 3
  out_of_reach_m: 0.005
  envelope_margin_m: 0.03
  ablation:
  - all
  run_unguided: true
  run_blind: true
  blind_budget_factor: 10.0
  robust_acceptance: true
  accept_max_foot_slip_mm: 15.0
  accept_both_feet_off_ticks: 0
perturbations:
  name: default
  acceptance:
    friction_85pct:
      friction_scale: 0.85
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    friction_115pct:
      friction_scale: 1.15
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    solver_iterations_150pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.5
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    time_step_67pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 0.6666666666666666
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    start_noise_seed11:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.6
      seed: 11
      mass_scale: 1.0
      torque_scale: 1.0
    mass_103pct_torque_93pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.03
      torque_scale: 0.93
  evaluation:
    friction_75pct:
      friction_scale: 0.75
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    friction_125pct:
      friction_scale: 1.25
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    solver_iterations_200pct:
      friction_scale: 1.0
      solver_iterations_scale: 2.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    time_step_50pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 0.5
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 1.0
    start_noise_seed101:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.5
      seed: 101
      mass_scale: 1.0
      torque_scale: 1.0
    start_noise_seed102:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.5
      seed: 102
      mass_scale: 1.0
      torque_scale: 1.0
    mass_105pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.05
      torque_scale: 1.0
    torque_90pct:
      friction_scale: 1.0
      solver_iterations_scale: 1.0
      time_step_scale: 1.0
      init_noise_deg: 0.0
      seed: null
      mass_scale: 1.0
      torque_scale: 0.9
experiment: generalisation
pipeline:
- generate
- slice
- learn
- search
- evaluate
environments: {}
report: paper1
seed: 0
workers: null
executor:
  name: local
plugins: {}
lake:
  root: ${oc.env:LOCOMO_LAKE,data/lake}
  reuse: true
  mcap: false
viz:
  rerun: true
  stages:
  - evaluate
  - locomote
