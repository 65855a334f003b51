robot:
  name: darwin_op
  trunk_link: body
  control_dt_s: 0.008
  total_mass_kg: 2.9
  standing_height_m: 0.4545
  links:
  - name: body
    mass_kg: 0.9756
    com_xyz_m:
    - -0.019663
    - 0.0
    - -0.039444
    inertia_diag_kgm2:
    - 0.003108
    - 0.006379
    - 0.005332
    geoms:
    - shape: box
      size_m:
      - 0.1
      - 0.11
      - 0.106
      xyz_m:
      - -0.02
      - 0.0
      - -0.035
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: neck
    mass_kg: 0.0244
    com_xyz_m:
    - -0.01657
    - -0.00071
    - 0.00142
    inertia_diag_kgm2:
    - 4.705e-06
    - 4.705e-06
    - 4.982e-06
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.033
      xyz_m:
      - 0.0
      - 0.0
      - -0.0165
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: head
    mass_kg: 0.158
    com_xyz_m:
    - 0.018548
    - 6.4e-05
    - 0.007706
    inertia_diag_kgm2:
    - 0.0002383
    - 0.0002018
    - 0.0002268
    geoms:
    - shape: box
      size_m:
      - 0.085
      - 0.1
      - 0.09
      xyz_m:
      - 0.005
      - 0.0
      - 0.0168
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: r_shoulder
    mass_kg: 0.0259
    com_xyz_m:
    - 0.01264
    - -0.00139
    - -0.01352
    inertia_diag_kgm2:
    - 3.291e-06
    - 3.291e-06
    - 2.698e-06
    geoms:
    - shape: box
      size_m:
      - 0.025
      - 0.025
      - 0.03
      xyz_m:
      - 0.0
      - 0.0
      - -0.008
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: r_upper_arm
    mass_kg: 0.1684
    com_xyz_m:
    - 0.000734
    - -0.00066
    - -0.036239
    inertia_diag_kgm2:
    - 9.613e-05
    - 9.613e-05
    - 3.438e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.075
      xyz_m:
      - 0.0
      - 0.0
      - -0.03
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: r_forearm
    mass_kg: 0.0593
    com_xyz_m:
    - 0.00251
    - 0.000834
    - -0.045838
    inertia_diag_kgm2:
    - 6.424e-05
    - 6.424e-05
    - 8.895e-06
    geoms:
    - shape: box
      size_m:
      - 0.03
      - 0.03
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
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: r_hip_yaw_link
    mass_kg: 0.0271
    com_xyz_m:
    - 0.01844
    - -0.00048
    - 0.0
    inertia_diag_kgm2:
    - 2.258e-06
    - 2.258e-06
    - 4.065e-06
    geoms:
    - shape: box
      size_m:
      - 0.03
      - 0.03
      - 0.03
      xyz_m:
      - 0.0
      - 0.0
      - 0.02
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: false
  - name: r_hip_roll_link
    mass_kg: 0.1671
    com_xyz_m:
    - -0.018242
    - -8.0e-05
    - -0.013873
    inertia_diag_kgm2:
    - 5.048e-05
    - 6.301e-05
    - 5.709e-05
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.04
      - 0.045
      xyz_m:
      - 0.0
      - 0.0
      - 0.0
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: r_thigh
    mass_kg: 0.119
    com_xyz_m:
    - 0.000692
    - 0.000323
    - -0.062965
    inertia_diag_kgm2:
    - 9.792e-05
    - 0.0001016
    - 2.801e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.035
      - 0.07
      xyz_m:
      - 0.0
      - 0.0
      - -0.0465
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: r_shank
    mass_kg: 0.0703
    com_xyz_m:
    - 0.006548
    - 0.000592
    - -0.053955
    inertia_diag_kgm2:
    - 5.785e-05
    - 5.785e-05
    - 1.435e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.07
      xyz_m:
      - 0.0
      - 0.0
      - -0.0465
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: r_ankle_link
    mass_kg: 0.1671
    com_xyz_m:
    - -0.018536
    - 0.000214
    - 0.013873
    inertia_diag_kgm2:
    - 5.048e-05
    - 6.301e-05
    - 5.709e-05
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.04
      - 0.04
      xyz_m:
      - 0.0
      - 0.0
      - 0.0
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: r_foot
    mass_kg: 0.0794
    com_xyz_m:
    - -0.000503
    - -0.009506
    - -0.025995
    inertia_diag_kgm2:
    - 2.994e-05
    - 7.407e-05
    - 0.0001018
    geoms: []
  - name: l_shoulder
    mass_kg: 0.0259
    com_xyz_m:
    - 0.01264
    - 0.00139
    - -0.01352
    inertia_diag_kgm2:
    - 3.291e-06
    - 3.291e-06
    - 2.698e-06
    geoms:
    - shape: box
      size_m:
      - 0.025
      - 0.025
      - 0.03
      xyz_m:
      - 0.0
      - 0.0
      - -0.008
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: l_upper_arm
    mass_kg: 0.1684
    com_xyz_m:
    - 0.000734
    - 0.00066
    - -0.036239
    inertia_diag_kgm2:
    - 9.613e-05
    - 9.613e-05
    - 3.438e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.075
      xyz_m:
      - 0.0
      - 0.0
      - -0.03
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: l_forearm
    mass_kg: 0.0593
    com_xyz_m:
    - 0.00251
    - -0.000834
    - -0.045838
    inertia_diag_kgm2:
    - 6.424e-05
    - 6.424e-05
    - 8.895e-06
    geoms:
    - shape: box
      size_m:
      - 0.03
      - 0.03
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
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: l_hip_yaw_link
    mass_kg: 0.0271
    com_xyz_m:
    - 0.01844
    - 0.00048
    - 0.0
    inertia_diag_kgm2:
    - 2.258e-06
    - 2.258e-06
    - 4.065e-06
    geoms:
    - shape: box
      size_m:
      - 0.03
      - 0.03
      - 0.03
      xyz_m:
      - 0.0
      - 0.0
      - 0.02
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: false
  - name: l_hip_roll_link
    mass_kg: 0.1671
    com_xyz_m:
    - -0.018242
    - 8.0e-05
    - -0.013873
    inertia_diag_kgm2:
    - 5.048e-05
    - 6.301e-05
    - 5.709e-05
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.04
      - 0.045
      xyz_m:
      - 0.0
      - 0.0
      - 0.0
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: l_thigh
    mass_kg: 0.119
    com_xyz_m:
    - 0.000692
    - -0.000323
    - -0.062965
    inertia_diag_kgm2:
    - 9.792e-05
    - 0.0001016
    - 2.801e-05
    geoms:
    - shape: box
      size_m:
      - 0.04
      - 0.035
      - 0.07
      xyz_m:
      - 0.0
      - 0.0
      - -0.0465
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: l_shank
    mass_kg: 0.0703
    com_xyz_m:
    - 0.006548
    - -0.000592
    - -0.053955
    inertia_diag_kgm2:
    - 5.785e-05
    - 5.785e-05
    - 1.435e-05
    geoms:
    - shape: box
      size_m:
      - 0.035
      - 0.035
      - 0.07
      xyz_m:
      - 0.0
      - 0.0
      - -0.0465
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.75
      - 0.75
      - 0.78
      - 1.0
      collision: true
  - name: l_ankle_link
    mass_kg: 0.1671
    com_xyz_m:
    - -0.018536
    - -0.000214
    - 0.013873
    inertia_diag_kgm2:
    - 5.048e-05
    - 6.301e-05
    - 5.709e-05
    geoms:
    - shape: box
      size_m:
      - 0.05
      - 0.04
      - 0.04
      xyz_m:
      - 0.0
      - 0.0
      - 0.0
      rpy_deg:
      - 0.0
      - 0.0
      - 0.0
      rgba:
      - 0.35
      - 0.35
      - 0.38
      - 1.0
      collision: true
  - name: l_foot
    mass_kg: 0.0794
    com_xyz_m:
    - -0.000503
    - 0.009506
    - -0.025995
    inertia_diag_kgm2:
    - 2.994e-05
    - 7.407e-05
    - 0.0001018
    geoms: []
  joints:
  - name: r_shoulder_pitch
    parent: body
    child: r_shoulder
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - -0.082
    - 0.0
    lower_deg: -180.0
    upper_deg: 180.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 1
    servo_direction: -1
    servo_offset_deg: 0.0
  - name: l_shoulder_pitch
    parent: body
    child: l_shoulder
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.082
    - 0.0
    lower_deg: -180.0
    upper_deg: 180.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 2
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
    - -0.016
    lower_deg: -180.0
    upper_deg: 30.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 3
    servo_direction: -1
    servo_offset_deg: -45.0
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
    - -0.016
    lower_deg: -30.0
    upper_deg: 180.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 4
    servo_direction: -1
    servo_offset_deg: 45.0
  - name: r_elbow
    parent: r_upper_arm
    child: r_forearm
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.06
    lower_deg: -160.0
    upper_deg: 5.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 5
    servo_direction: -1
    servo_offset_deg: -90.0
  - name: l_elbow
    parent: l_upper_arm
    child: l_forearm
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - -0.06
    lower_deg: -160.0
    upper_deg: 5.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 6
    servo_direction: 1
    servo_offset_deg: -90.0
  - name: r_hip_yaw
    parent: body
    child: r_hip_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - -0.037
    - -0.1222
    lower_deg: -53.0
    upper_deg: 123.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 7
    servo_direction: -1
    servo_offset_deg: 0.0
  - name: l_hip_yaw
    parent: body
    child: l_hip_yaw_link
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - 0.037
    - -0.1222
    lower_deg: -123.0
    upper_deg: 53.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 8
    servo_direction: -1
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
    lower_deg: -59.0
    upper_deg: 45.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 9
    servo_direction: -1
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
    lower_deg: -45.0
    upper_deg: 59.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 10
    servo_direction: -1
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
    lower_deg: -100.0
    upper_deg: 34.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 11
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
    lower_deg: -100.0
    upper_deg: 34.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 12
    servo_direction: -1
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
    - -0.093
    lower_deg: -6.0
    upper_deg: 130.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 13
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
    - -0.093
    lower_deg: -6.0
    upper_deg: 130.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 14
    servo_direction: -1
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
    - -0.093
    lower_deg: -80.0
    upper_deg: 72.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 15
    servo_direction: -1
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
    - -0.093
    lower_deg: -80.0
    upper_deg: 72.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 16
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
    lower_deg: -44.0
    upper_deg: 63.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 17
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
    lower_deg: -63.0
    upper_deg: 44.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 18
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: head_pan
    parent: body
    child: neck
    axis:
    - 0.0
    - 0.0
    - 1.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.051
    lower_deg: -90.0
    upper_deg: 90.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 19
    servo_direction: 1
    servo_offset_deg: 0.0
  - name: head_tilt
    parent: neck
    child: head
    axis:
    - 0.0
    - 1.0
    - 0.0
    origin_xyz_m:
    - 0.0
    - 0.0
    - 0.0
    lower_deg: -55.0
    upper_deg: 25.0
    servo:
      max_torque_nm: 2.5
      max_velocity_rad_s: 5.76
      kp_per_s: 15.0
      kd: 1.0
    origin_rpy_deg:
    - 0.0
    - 0.0
    - 0.0
    servo_id: 20
    servo_direction: -1
    servo_offset_deg: 0.0
  feet:
  - part: l_foot
    link: l_foot
    sole_size_m:
    - 0.105
    - 0.066
    - 0.013
    sole_xyz_m:
    - 0.0
    - 0.005
    - -0.027
  - part: r_foot
    link: r_foot
    sole_size_m:
    - 0.105
    - 0.066
    - 0.013
    sole_xyz_m:
    - 0.0
    - -0.005
    - -0.027
  hands:
  - part: l_hand
    link: l_forearm
    radius_m: 0.015
    xyz_m:
    - 0.0
    - 0.0
    - -0.114
  - part: r_hand
    link: r_forearm
    radius_m: 0.015
    xyz_m:
    - 0.0
    - 0.0
    - -0.114
  imu_xyz_m:
  - -0.01
  - 0.0
  - -0.03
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
  mass_scale: 1.0
  torque_scale: 1.0
env:
  name: flat
  chair_height_mm: 120.0
  slope_deg: 0.0
  friction: 0.8
  init_noise_deg: 0.0
  chair:
    present: false
    depth_mm: 160.0
    width_mm: 140.0
    front_edge_ahead_of_hip_mm: 15.0
    friction: 0.8
  physics:
    time_step_s: 0.001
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
  name: locomotion
  body_length_m: ${robot.standing_height_m}
  walk:
    tick_ms: 8
    period_ms: 600
    dsp_ratio: 0.25
    foot_height_mm: 20
    swing_rl_mm: 20
    swing_td_mm: 5
    x_offset_mm: -10
    y_offset_mm: 5
    z_offset_mm: 20
    hip_pitch_offset_deg: 13
    arm_swing_gain_deg_per_mm: 1.5
    x_max_mm: 24
    y_max_mm: 25
    a_max_deg: 15
    alpha: 0.25
    beta: 0.5
    coupling_per_s: 2.0
    phase_offsets_deg:
      l_leg: 0
      r_leg: 180
      sway: 90
      l_lift: 90
      r_lift: 270
      l_arm: 0
      r_arm: 180
    bob_phase_offset_deg: -90
    initial_phase_deg: -90
    start_ramp_s: 0.6
    stop_amplitude: 0.02
    pose_deg:
      r_shoulder_pitch: 0
      l_shoulder_pitch: 0
      r_shoulder_roll: -10
      l_shoulder_roll: 10
      r_elbow: -30
      l_elbow: -30
      head_pan: 0
      head_tilt: 0
    balance_hip_roll_s: 0.0
    balance_ankle_roll_s: 0.05
    balance_knee_s: 0.0
    balance_ankle_pitch_s: 0.1
    servo_lead_ms: 67
    zmp_tolerance_mm: 5
    zmp_filter_ms: 300
    zmp_slow_per_mm: 0.005
    zmp_min_speed_scale: 0.6
    heading_hold_per_rad: 2.0
    heading_hold_max_amp: 0.3
  pages:
    modes:
      forward_crawl: to_pitch_trot
      backward_crawl: to_back_crawl
      handstand: to_handstand
      in_place_hop: in_place_hop
      forward_hop: forward_hop
    pages:
      init:
        robotis_page: 1
        steps:
        - move_s: 1.0
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -30
            l_elbow: -30
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -10
            l_hip_pitch: -10
            r_knee: 20
            l_knee: 20
            r_ankle_pitch: -10
            l_ankle_pitch: -10
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
      walk_ready:
        robotis_page: 9
        steps:
        - move_s: 1.0
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -30
            l_elbow: -30
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: -0.86
            l_hip_roll: 0.86
            r_hip_pitch: -36.15
            l_hip_pitch: -36.15
            r_knee: 53.19
            l_knee: 53.19
            r_ankle_pitch: -30.04
            l_ankle_pitch: -30.04
            r_ankle_roll: 0.86
            l_ankle_roll: -0.86
            head_pan: 0
            head_tilt: 0
      sit:
        robotis_page: 15
        steps:
        - move_s: 0.8
          joints_deg:
            r_hip_pitch: -40
            l_hip_pitch: -40
            r_knee: 75
            l_knee: 75
            r_ankle_pitch: -35
            l_ankle_pitch: -35
            r_shoulder_pitch: -10
            l_shoulder_pitch: -10
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -30
            l_shoulder_pitch: -30
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -60
            l_elbow: -60
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -65
            l_hip_pitch: -65
            r_knee: 125
            l_knee: 125
            r_ankle_pitch: -60
            l_ankle_pitch: -60
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
      stand:
        robotis_page: 16
        steps:
        - move_s: 0.8
          joints_deg:
            r_hip_pitch: -40
            l_hip_pitch: -40
            r_knee: 75
            l_knee: 75
            r_ankle_pitch: -35
            l_ankle_pitch: -35
            r_shoulder_pitch: -10
            l_shoulder_pitch: -10
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -30
            l_elbow: -30
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: -0.86
            l_hip_roll: 0.86
            r_hip_pitch: -36.15
            l_hip_pitch: -36.15
            r_knee: 53.19
            l_knee: 53.19
            r_ankle_pitch: -30.04
            l_ankle_pitch: -30.04
            r_ankle_roll: 0.86
            l_ankle_roll: -0.86
            head_pan: 0
            head_tilt: 0
      get_up_prone:
        robotis_page: 10
        next: crawl_to_squat
        steps:
        - move_s: 0.4
          joints_deg:
            r_shoulder_roll: -75
            l_shoulder_roll: 75
            head_tilt: -25
        - move_s: 0.4
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
        - move_s: 0.8
          joints_deg:
            r_shoulder_roll: -10
            l_shoulder_roll: 10
        - move_s: 0.8
          pause_s: 0.5
          joints_deg:
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_ankle_pitch: -40
            l_ankle_pitch: -40
            r_shoulder_pitch: -110
            l_shoulder_pitch: -110
        - move_s: 0.8
          pause_s: 0.5
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
      get_up_supine:
        robotis_page: 11
        next: get_up_prone
        steps:
        - move_s: 0.4
          joints_deg:
            r_shoulder_pitch: 70
            l_shoulder_pitch: 70
            r_shoulder_roll: -15
            l_shoulder_roll: 15
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            head_tilt: 25
        - move_s: 0.3
          pause_s: 0.6
          joints_deg:
            r_knee: 130
            l_knee: 130
            r_ankle_pitch: 30
            l_ankle_pitch: 30
            r_shoulder_pitch: 150
            l_shoulder_pitch: 150
        - move_s: 0.8
          pause_s: 0.5
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: 0
            l_hip_pitch: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_knee: 0
            l_knee: 0
            r_ankle_pitch: 0
            l_ankle_pitch: 0
            head_pan: 0
            head_tilt: 0
      to_crawl:
        next: forward_crawl
        steps:
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: -20
            l_elbow: -20
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -56
            l_ankle_pitch: -56
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -72
            l_ankle_pitch: -72
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
      to_back_crawl:
        next: backward_crawl
        steps:
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: -20
            l_elbow: -20
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -56
            l_ankle_pitch: -56
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -72
            l_ankle_pitch: -72
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
        - move_s: 0.6
          pause_s: 0.2
          joints_deg:
            r_shoulder_pitch: -113.1
            l_shoulder_pitch: -113.1
            r_elbow: -8.0
            l_elbow: -8.0
            r_hip_pitch: -54.3
            l_hip_pitch: -54.3
            r_knee: 45.0
            l_knee: 45.0
            r_ankle_pitch: -38.3
            l_ankle_pitch: -38.3
      forward_crawl:
        repeat: 6
        next: from_crawl
        exit: from_crawl
        steps:
        - move_s: 0.227
          joints_deg:
            l_shoulder_pitch: -84.2
            l_elbow: -67.2
            r_shoulder_pitch: -78.7
            r_elbow: 0.0
            r_hip_pitch: -96.4
            r_knee: 102.6
            r_ankle_pitch: -66.3
            l_hip_pitch: -58.6
            l_knee: 41.8
            l_ankle_pitch: -25.5
        - move_s: 0.14
          joints_deg:
            l_elbow: -4.5
            r_knee: 58.3
            r_ankle_pitch: -72.0
        - move_s: 0.227
          joints_deg:
            r_shoulder_pitch: -84.2
            r_elbow: -67.2
            l_shoulder_pitch: -78.7
            l_elbow: 0.0
            l_hip_pitch: -96.4
            l_knee: 102.6
            l_ankle_pitch: -66.3
            r_hip_pitch: -58.6
            r_knee: 41.8
            r_ankle_pitch: -25.5
        - move_s: 0.14
          joints_deg:
            r_elbow: -4.5
            l_knee: 58.3
            l_ankle_pitch: -72.0
      to_crawl_walk:
        next: forward_walk
        steps:
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: -20
            l_elbow: -20
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -56
            l_ankle_pitch: -56
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -72
            l_ankle_pitch: -72
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
        - move_s: 0.6
          pause_s: 0.2
          joints_deg:
            l_elbow: 0.0
            r_elbow: -30.0
            l_shoulder_pitch: -102.0
            r_shoulder_pitch: -105.0
            l_hip_pitch: -56.3
            r_hip_pitch: -83.7
            l_knee: 18.9
            r_knee: 54.6
            l_ankle_pitch: -58.2
            r_ankle_pitch: -66.5
            l_shoulder_roll: 20.0
            r_shoulder_roll: -20.0
            l_ankle_roll: 0.0
            r_ankle_roll: 0.0
      forward_walk:
        repeat: 6
        next: from_crawl
        exit: from_crawl
        steps:
        - move_s: 0.226
          joints_deg:
            l_elbow: 0.0
            r_elbow: 0.0
            l_shoulder_pitch: -111.7
            r_shoulder_pitch: -148.9
            l_hip_pitch: -76.2
            r_hip_pitch: -79.5
            l_knee: 61.8
            r_knee: 46.8
            l_ankle_pitch: -70.0
            r_ankle_pitch: -70.5
            l_shoulder_roll: 30.4
            r_shoulder_roll: -26.2
            l_ankle_roll: -11.7
            r_ankle_roll: -11.7
        - move_s: 0.276
          joints_deg:
            l_elbow: 0.0
            r_elbow: 0.0
            l_shoulder_pitch: -102.4
            r_shoulder_pitch: -139.6
            l_hip_pitch: -91.7
            r_hip_pitch: -72.7
            l_knee: 59.2
            r_knee: 38.8
            l_ankle_pitch: -70.7
            r_ankle_pitch: -69.2
            l_shoulder_roll: 27.4
            r_shoulder_roll: -29.2
            l_ankle_roll: -13.4
            r_ankle_roll: -13.4
        - move_s: 0.272
          joints_deg:
            l_elbow: -64.8
            r_elbow: 0.0
            l_shoulder_pitch: -125.6
            r_shoulder_pitch: -130.3
            l_hip_pitch: -85.7
            r_hip_pitch: -65.2
            l_knee: 53.5
            r_knee: 28.7
            l_ankle_pitch: -71.0
            r_ankle_pitch: -66.7
            l_shoulder_roll: 25.1
            r_shoulder_roll: -31.6
            l_ankle_roll: -5.1
            r_ankle_roll: -5.1
        - move_s: 0.276
          joints_deg:
            l_elbow: 0.0
            r_elbow: 0.0
            l_shoulder_pitch: -148.9
            r_shoulder_pitch: -121.0
            l_hip_pitch: -79.5
            r_hip_pitch: -55.7
            l_knee: 46.8
            r_knee: 14.4
            l_ankle_pitch: -70.5
            r_ankle_pitch: -61.9
            l_shoulder_roll: 25.2
            r_shoulder_roll: -31.5
            l_ankle_roll: 7.1
            r_ankle_roll: 7.1
        - move_s: 0.272
          joints_deg:
            l_elbow: 0.0
            r_elbow: 0.0
            l_shoulder_pitch: -139.6
            r_shoulder_pitch: -111.7
            l_hip_pitch: -72.7
            r_hip_pitch: -76.2
            l_knee: 38.8
            r_knee: 61.8
            l_ankle_pitch: -69.2
            r_ankle_pitch: -70.0
            l_shoulder_roll: 27.7
            r_shoulder_roll: -29.0
            l_ankle_roll: 13.9
            r_ankle_roll: 13.9
        - move_s: 0.276
          joints_deg:
            l_elbow: 0.0
            r_elbow: 0.0
            l_shoulder_pitch: -130.3
            r_shoulder_pitch: -102.4
            l_hip_pitch: -65.2
            r_hip_pitch: -91.7
            l_knee: 28.7
            r_knee: 59.2
            l_ankle_pitch: -66.7
            r_ankle_pitch: -70.7
            l_shoulder_roll: 30.6
            r_shoulder_roll: -26.0
            l_ankle_roll: 10.2
            r_ankle_roll: 10.2
        - move_s: 0.272
          joints_deg:
            l_elbow: 0.0
            r_elbow: -64.8
            l_shoulder_pitch: -121.0
            r_shoulder_pitch: -125.6
            l_hip_pitch: -55.7
            r_hip_pitch: -85.7
            l_knee: 14.4
            r_knee: 53.5
            l_ankle_pitch: -61.9
            r_ankle_pitch: -71.0
            l_shoulder_roll: 31.9
            r_shoulder_roll: -24.8
            l_ankle_roll: -1.1
            r_ankle_roll: -1.1
      backward_crawl:
        repeat: 6
        next: from_crawl
        exit: from_crawl
        steps:
        - move_s: 0.25
          joints_deg:
            l_shoulder_pitch: -100.0
            l_elbow: -56.8
            r_shoulder_pitch: -125.7
            r_elbow: 0.0
            r_hip_pitch: -48.4
            r_knee: 105.6
            r_ankle_pitch: -13.1
            l_hip_pitch: -86.5
            l_knee: 42.0
            l_ankle_pitch: -63.2
        - move_s: 0.7
          joints_deg:
            l_elbow: -8.3
            r_knee: 26.5
            r_ankle_pitch: -13.2
        - move_s: 0.25
          joints_deg:
            r_shoulder_pitch: -100.0
            r_elbow: -56.8
            l_shoulder_pitch: -125.7
            l_elbow: 0.0
            l_hip_pitch: -48.4
            l_knee: 105.6
            l_ankle_pitch: -13.1
            r_hip_pitch: -86.5
            r_knee: 42.0
            r_ankle_pitch: -63.2
        - move_s: 0.7
          joints_deg:
            r_elbow: -8.3
            l_knee: 26.5
            l_ankle_pitch: -13.2
      from_crawl:
        next: crawl_to_squat
        steps:
        - move_s: 0.6
          pause_s: 0.4
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
      crawl_to_squat:
        next: squat_push
        steps:
        - move_s: 0.6
          pause_s: 0.3
          joints_deg:
            r_shoulder_pitch: -55
            l_shoulder_pitch: -55
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 130
            l_knee: 130
            r_ankle_pitch: -72
            l_ankle_pitch: -72
            head_tilt: 0
        - move_s: 0.15
          joints_deg:
            r_elbow: -50
        - move_s: 0.2
          joints_deg:
            r_shoulder_pitch: -35
        - move_s: 0.2
          pause_s: 0.2
          joints_deg:
            r_elbow: 0
        - move_s: 0.15
          joints_deg:
            l_elbow: -50
        - move_s: 0.2
          joints_deg:
            l_shoulder_pitch: -35
        - move_s: 0.2
          pause_s: 0.3
          joints_deg:
            l_elbow: 0
      squat_push:
        next: stand
        steps:
        - move_s: 0.25
          joints_deg:
            r_shoulder_pitch: -150
            l_shoulder_pitch: -150
            r_ankle_pitch: -56
            l_ankle_pitch: -56
            r_hip_pitch: -100
            l_hip_pitch: -100
            head_tilt: 20
        - move_s: 0.3
          joints_deg:
            r_shoulder_pitch: -20
            l_shoulder_pitch: -20
            r_elbow: -20
            l_elbow: -20
        - move_s: 1.2
          pause_s: 0.3
          joints_deg:
            r_shoulder_pitch: -30
            l_shoulder_pitch: -30
            r_elbow: -60
            l_elbow: -60
            r_hip_pitch: -65
            l_hip_pitch: -65
            r_knee: 125
            l_knee: 125
            r_ankle_pitch: -60
            l_ankle_pitch: -60
            head_tilt: 0
      to_handstand:
        next: handstand
        steps:
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -60.0
            l_shoulder_pitch: -60.0
            r_elbow: -20.0
            l_elbow: -20.0
            r_hip_pitch: -100.0
            l_hip_pitch: -100.0
            r_knee: 120.0
            l_knee: 120.0
            r_ankle_pitch: -56.0
            l_ankle_pitch: -56.0
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -60.0
            l_shoulder_pitch: -60.0
            r_elbow: 0.0
            l_elbow: 0.0
            r_hip_pitch: -100.0
            l_hip_pitch: -100.0
            r_knee: 120.0
            l_knee: 120.0
            r_ankle_pitch: -72.0
            l_ankle_pitch: -72.0
        - move_s: 1.2
          joints_deg:
            r_shoulder_pitch: -60.0
            l_shoulder_pitch: -60.0
            r_elbow: -46.9
            l_elbow: -46.9
            head_tilt: -8.0
            r_hip_pitch: -89.8
            l_hip_pitch: -89.8
            r_knee: 77.8
            l_knee: 77.8
            r_ankle_pitch: 26.5
            l_ankle_pitch: 26.5
        - move_s: 0.919
          pause_s: 0.2
          joints_deg:
            r_shoulder_pitch: -60.0
            l_shoulder_pitch: -60.0
            r_elbow: -62.1
            l_elbow: -62.1
            head_tilt: -25
            r_hip_pitch: -100.0
            l_hip_pitch: -100.0
            r_knee: 0.0
            l_knee: 0.0
            r_ankle_pitch: 29.9
            l_ankle_pitch: 29.9
      handstand:
        repeat: 5
        next: from_handstand
        exit: from_handstand
        steps:
        - move_s: 0.3
          pause_s: 0.2
          joints_deg:
            r_shoulder_pitch: -64
            l_shoulder_pitch: -56
        - move_s: 0.3
          pause_s: 0.2
          joints_deg:
            r_shoulder_pitch: -56
            l_shoulder_pitch: -64
      from_handstand:
        next: get_up_prone
        steps:
        - move_s: 0.6
          pause_s: 0.3
          joints_deg:
            r_knee: 130
            l_knee: 130
            r_ankle_pitch: 0
            l_ankle_pitch: 0
        - move_s: 0.4
          pause_s: 0.3
          joints_deg:
            r_elbow: 0
            l_elbow: 0
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            head_tilt: 0
        - move_s: 0.8
          pause_s: 0.5
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: 0
            l_hip_pitch: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_knee: 0
            l_knee: 0
            r_ankle_pitch: 0
            l_ankle_pitch: 0
            head_pan: 0
            head_tilt: 0
      in_place_hop:
        repeat: 3
        exit: walk_ready
        steps:
        - move_s: 0.232
          joints_deg:
            r_shoulder_pitch: 25.4
            l_shoulder_pitch: 25.4
            r_hip_pitch: -66.1
            l_hip_pitch: -66.1
            r_knee: 85.3
            l_knee: 85.3
            r_ankle_pitch: -43.7
            l_ankle_pitch: -43.7
        - move_s: 0.031
          joints_deg:
            r_shoulder_pitch: -46.7
            l_shoulder_pitch: -46.7
            r_hip_pitch: 6.7
            l_hip_pitch: 6.7
            r_knee: 27.3
            l_knee: 27.3
            r_ankle_pitch: 4.9
            l_ankle_pitch: 4.9
        - move_s: 0.043
          joints_deg:
            r_shoulder_pitch: 0.0
            l_shoulder_pitch: 0.0
            r_hip_pitch: -40.2
            l_hip_pitch: -40.2
            r_knee: 122.2
            l_knee: 122.2
            r_ankle_pitch: -72
            l_ankle_pitch: -72
        - move_s: 0.229
          pause_s: 0.08
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -30
            l_elbow: -30
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: -0.86
            l_hip_roll: 0.86
            r_hip_pitch: -36.15
            l_hip_pitch: -36.15
            r_knee: 53.19
            l_knee: 53.19
            r_ankle_pitch: -30.04
            l_ankle_pitch: -30.04
            r_ankle_roll: 0.86
            l_ankle_roll: -0.86
            head_pan: 0
            head_tilt: 0
      forward_hop:
        repeat: 6
        exit: walk_ready
        steps:
        - move_s: 0.2
          joints_deg:
            r_shoulder_pitch: 13.8
            l_shoulder_pitch: 13.8
            r_hip_pitch: -70.7
            l_hip_pitch: -70.7
            r_knee: 63.3
            l_knee: 63.3
            r_ankle_pitch: -36.3
            l_ankle_pitch: -36.3
        - move_s: 0.037
          joints_deg:
            r_shoulder_pitch: -68.4
            l_shoulder_pitch: -68.4
            r_hip_pitch: -2.8
            l_hip_pitch: -2.8
            r_knee: 61.2
            l_knee: 61.2
            r_ankle_pitch: -0.1
            l_ankle_pitch: -0.1
        - move_s: 0.053
          joints_deg:
            r_shoulder_pitch: 0.0
            l_shoulder_pitch: 0.0
            r_hip_pitch: -70.9
            l_hip_pitch: -70.9
            r_knee: 123.3
            l_knee: 123.3
            r_ankle_pitch: -64.1
            l_ankle_pitch: -64.1
        - move_s: 0.215
          pause_s: 0.09
          joints_deg:
            r_shoulder_pitch: 0
            l_shoulder_pitch: 0
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: -30
            l_elbow: -30
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: -0.86
            l_hip_roll: 0.86
            r_hip_pitch: -36.15
            l_hip_pitch: -36.15
            r_knee: 53.19
            l_knee: 53.19
            r_ankle_pitch: -30.04
            l_ankle_pitch: -30.04
            r_ankle_roll: 0.86
            l_ankle_roll: -0.86
            head_pan: 0
            head_tilt: 0
      to_pitch_trot:
        next: pitched_trot
        steps:
        - move_s: 0.8
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: -20
            l_elbow: -20
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -56
            l_ankle_pitch: -56
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -60
            l_shoulder_pitch: -60
            r_elbow: 0
            l_elbow: 0
            r_hip_pitch: -100
            l_hip_pitch: -100
            r_knee: 120
            l_knee: 120
            r_ankle_pitch: -72
            l_ankle_pitch: -72
        - move_s: 0.6
          joints_deg:
            r_shoulder_pitch: -90
            l_shoulder_pitch: -90
            r_shoulder_roll: -10
            l_shoulder_roll: 10
            r_elbow: 0
            l_elbow: 0
            r_hip_yaw: 0
            l_hip_yaw: 0
            r_hip_roll: 0
            l_hip_roll: 0
            r_hip_pitch: -90
            l_hip_pitch: -90
            r_knee: 30
            l_knee: 30
            r_ankle_pitch: -30
            l_ankle_pitch: -30
            r_ankle_roll: 0
            l_ankle_roll: 0
            head_pan: 0
            head_tilt: 0
        - move_s: 0.8
          pause_s: 0.2
          joints_deg:
            l_ankle_pitch: -66.5
            l_elbow: -31.9
            l_hip_pitch: -99.8
            l_knee: 91.5
            l_shoulder_pitch: -37.2
            l_shoulder_roll: 8.1
            r_ankle_pitch: -48.8
            r_elbow: -31.9
            r_hip_pitch: -34.5
            r_knee: 27.5
            r_shoulder_pitch: -73.9
            r_shoulder_roll: -8.1
      pitched_trot:
        repeat: 6
        next: from_crawl
        exit: from_crawl
        steps:
        - move_s: 0.28
          joints_deg:
            l_ankle_pitch: -71.4
            l_elbow: -73.9
            l_hip_pitch: -65.6
            l_knee: 62.3
            l_shoulder_pitch: -29.2
            l_shoulder_roll: 8.1
            r_ankle_pitch: -72.0
            r_elbow: -48.9
            r_hip_pitch: -67.9
            r_knee: 74.1
            r_shoulder_pitch: -45.2
            r_shoulder_roll: -8.1
        - move_s: 0.2
          pause_s: 0.18
          joints_deg:
            l_ankle_pitch: -48.8
            l_elbow: -31.9
            l_hip_pitch: -34.5
            l_knee: 27.5
            l_shoulder_pitch: -73.9
            l_shoulder_roll: 8.1
            r_ankle_pitch: -66.5
            r_elbow: -31.9
            r_hip_pitch: -99.8
            r_knee: 91.5
            r_shoulder_pitch: -37.2
            r_shoulder_roll: -8.1
        - move_s: 0.28
          joints_deg:
            l_ankle_pitch: -72.0
            l_elbow: -48.9
            l_hip_pitch: -67.9
            l_knee: 74.1
            l_shoulder_pitch: -45.2
            l_shoulder_roll: 8.1
            r_ankle_pitch: -71.4
            r_elbow: -73.9
            r_hip_pitch: -65.6
            r_knee: 62.3
            r_shoulder_pitch: -29.2
            r_shoulder_roll: -8.1
        - move_s: 0.2
          pause_s: 0.18
          joints_deg:
            l_ankle_pitch: -66.5
            l_elbow: -31.9
            l_hip_pitch: -99.8
            l_knee: 91.5
            l_shoulder_pitch: -37.2
            l_shoulder_roll: 8.1
            r_ankle_pitch: -48.8
            r_elbow: -31.9
            r_hip_pitch: -34.5
            r_knee: 27.5
            r_shoulder_pitch: -73.9
            r_shoulder_roll: -8.1
  walk_runs:
    forward:
      x_amp: 1.0
      y_amp: 0.0
      a_amp: 0.0
      duration_s: 20.0
      stop_s: 2.0
      zmp_action: slow
      phase_kick_s: null
      phase_kick_deg: {}
    turn:
      x_amp: 0.0
      y_amp: 0.0
      a_amp: 1.0
      duration_s: 10.0
      stop_s: 2.0
      zmp_action: slow
      phase_kick_s: null
      phase_kick_deg: {}
    strafe:
      x_amp: 0.0
      y_amp: 1.0
      a_amp: 0.0
      duration_s: 10.0
      stop_s: 2.0
      zmp_action: slow
      phase_kick_s: null
      phase_kick_deg: {}
    phase_kick:
      x_amp: 1.0
      y_amp: 0.0
      a_amp: 0.0
      duration_s: 8.0
      stop_s: 2.0
      zmp_action: slow
      phase_kick_s: 4.0
      phase_kick_deg:
        l_leg: 90.0
        l_lift: 90.0
        sway: -45.0
  modes:
    forward_crawl:
      pages:
      - walk_ready
      - to_pitch_trot
      start_posture: standing
      cycle_page: pitched_trot
      cycles: 6
      posture: crawl
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
    backward_crawl:
      pages:
      - walk_ready
      - to_back_crawl
      start_posture: standing
      cycle_page: backward_crawl
      cycles: 6
      posture: crawl
      direction: -1.0
      hold_s: 1.0
      zmp_action: log
    handstand:
      pages:
      - walk_ready
      - to_handstand
      start_posture: standing
      cycle_page: handstand
      cycles: 5
      posture: inverted
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
    in_place_hop:
      pages:
      - walk_ready
      - in_place_hop
      start_posture: standing
      cycle_page: in_place_hop
      cycles: 6
      posture: hop
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
    forward_hop:
      pages:
      - walk_ready
      - forward_hop
      start_posture: standing
      cycle_page: forward_hop
      cycles: 6
      posture: hop
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
  basics:
    sit_stand:
      pages:
      - walk_ready
      - sit
      - stand
      start_posture: standing
      cycle_page: null
      cycles: 5
      posture: stand
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
    get_up_prone:
      pages:
      - get_up_prone
      start_posture: prone
      cycle_page: null
      cycles: 5
      posture: stand
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
    get_up_supine:
      pages:
      - get_up_supine
      start_posture: supine
      cycle_page: null
      cycles: 5
      posture: stand
      direction: 1.0
      hold_s: 1.0
      zmp_action: log
  fall:
    stand_tilt_deg: 50.0
    crawl_chest_down_deg: 25.0
    inverted_head_down_deg: 45.0
    side_roll_deg: 60.0
    lost_posture_s: 0.3
    lying_com_height_m: 0.08
    end_upright_deg: 25.0
    end_height_fraction: 0.75
  snapshots:
    frames: 8
    width_px: 240
    height_px: 200
    distance_m: 0.8
    yaw_deg: 0.0
    pitch_deg: -3.0
  min_flight_s: 0.016
  robust_perturbations: null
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
  retarget_slope: trained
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
  - GP_1
  - GP_2
  - GP_3
  - GP_4
  - GP_5
  - GP_1+GP_3+GP_4
  - GP_1+GP_2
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
experiment: paper2
pipeline:
- locomote
environments: {}
report: paper2
seed: 0
workers: 2
executor:
  name: local
plugins: {}
lake:
  root: /tmp/lake_p2s10b
  reuse: true
  mcap: false
viz:
  rerun: true
  stages:
  - evaluate
  - locomote
