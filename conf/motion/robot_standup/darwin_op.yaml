# DARwIn-OP stand-up training library defaults (schema: locomo/motions/standup.py). The HOAP-1
# box and held arms (robot_standup/hoap1.yaml), which motion=standup used for every robot before
# robots carried their own; not tuned for the DARwIn-OP (paper 2 has no stand-up library). The
# hip box is HOAP-1's cut at the DARwIn-OP's -100 deg hip-pitch limit (conf/robot/darwin_op.yaml),
# which its servos clipped the deeper targets to.
hip_pitch_deg: [-100.0, -95.0]
knee_deg: [70.0, 120.0]
ankle_pitch_deg: [-45.0, 0.0]
hold_deg:
  l_shoulder_pitch: -60.0
  r_shoulder_pitch: -60.0
# The training chair (train_env.chair_height_mm): HOAP-1's 120 mm seat, as above.
training_chair_height_mm: 120.0
