# @package _global_
# Paper 2: DARwIn-OP multi-modal locomotion (CPG walk + motion pages), pybullet instead of
# Webots. One stage runs the walks, the Table I modes and the basic pages; the report compares
# them with the paper's Table I.
defaults:
  - override /robot: darwin_op
  - override /env: flat
  - override /motion: locomotion

experiment: paper2
report: paper2
pipeline: [locomote]
env:
  physics:
    # 1 ms physics steps (8 per control tick). At the default 2 ms the DC-motor damping of
    # the light DARwIn-OP arm links (applied explicitly by pybullet) is unstable under contact:
    # pushing on the floor with the hands (get-ups, crawling) can blow the model up.
    time_step_s: 0.001
