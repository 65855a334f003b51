# Re-derive the handstand entry (to_handstand steps 2-3, conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/handstand.yaml --workers 2 --out best.yaml
# Scored on the whole handstand run from hands-and-feet on: time held inverted (trunk head-down,
# feet off the floor), a shaping term for how far the trunk turns over, falls penalised.
mode: handstand
cycles: 3
hold_s: 0.2
overrides: ["+experiment=paper2"]
search: {population: 20, elite: 5, iterations: 12, seed: 0, init_sigma_fraction: 0.3}
objective: {held: 1.0, inversion: 0.5, fall: 0.5, lost_posture: 0.2}
tune:
  page: to_handstand
  params:
    - {name: pike_shoulder, low: -180, high: -60, slots: [{step: 2, joint: l_shoulder_pitch}, {step: 2, joint: r_shoulder_pitch}]}
    - {name: pike_elbow, low: -95, high: 0, slots: [{step: 2, joint: l_elbow}, {step: 2, joint: r_elbow}]}
    - {name: pike_hip, low: -100, high: 29, slots: [{step: 2, joint: l_hip_pitch}, {step: 2, joint: r_hip_pitch}]}
    - {name: pike_knee, low: 0, high: 130, slots: [{step: 2, joint: l_knee}, {step: 2, joint: r_knee}]}
    - {name: pike_ankle, low: -72, high: 72, slots: [{step: 2, joint: l_ankle_pitch}, {step: 2, joint: r_ankle_pitch}]}
    - {name: pike_head, low: -25, high: 25, slots: [{step: 2, joint: head_tilt}]}
    - {name: pike_s, low: 0.2, high: 1.2, slots: [{step: 2, time: move_s}]}
    - {name: invert_shoulder, low: -180, high: -60, slots: [{step: 3, joint: l_shoulder_pitch}, {step: 3, joint: r_shoulder_pitch}]}
    - {name: invert_elbow, low: -95, high: 0, slots: [{step: 3, joint: l_elbow}, {step: 3, joint: r_elbow}]}
    - {name: invert_hip, low: -100, high: 29, slots: [{step: 3, joint: l_hip_pitch}, {step: 3, joint: r_hip_pitch}]}
    - {name: invert_knee, low: 0, high: 130, slots: [{step: 3, joint: l_knee}, {step: 3, joint: r_knee}]}
    - {name: invert_ankle, low: -72, high: 72, slots: [{step: 3, joint: l_ankle_pitch}, {step: 3, joint: r_ankle_pitch}]}
    - {name: invert_head, low: -25, high: 25, slots: [{step: 3, joint: head_tilt}]}
    - {name: invert_s, low: 0.2, high: 1.2, slots: [{step: 3, time: move_s}]}
