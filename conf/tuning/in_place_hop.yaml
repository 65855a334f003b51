# Re-derive the in_place_hop page (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/in_place_hop.yaml --workers 2 --out best.yaml
# Steps: 0 crouch (arms back), 1 push off (legs extend at the servos' speed limit), 2 tuck,
# 3 land. Scored on 3 cycles: the shortest flight of a cycle, displacement penalised either way; falls penalised.
mode: in_place_hop
cycles: 3
hold_s: 0.5
overrides: ["+experiment=paper2"]
search: {population: 20, elite: 5, iterations: 12, seed: 0, init_sigma_fraction: 0.3}
objective: {min_flight: 20.0, abs_displacement: 2.0, lateral: 1.0, fall: 1.0, lost_posture: 1.0}
tune:
  page: in_place_hop
  params:
    - {name: crouch_shoulder, low: -30, high: 90, slots: [{step: 0, joint: l_shoulder_pitch}, {step: 0, joint: r_shoulder_pitch}]}
    - {name: crouch_hip, low: -100, high: -20, slots: [{step: 0, joint: l_hip_pitch}, {step: 0, joint: r_hip_pitch}]}
    - {name: crouch_knee, low: 40, high: 130, slots: [{step: 0, joint: l_knee}, {step: 0, joint: r_knee}]}
    - {name: crouch_ankle, low: -72, high: 0, slots: [{step: 0, joint: l_ankle_pitch}, {step: 0, joint: r_ankle_pitch}]}
    - {name: crouch_s, low: 0.2, high: 0.8, slots: [{step: 0, time: move_s}]}
    - {name: push_shoulder, low: -120, high: 30, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: push_hip, low: -70, high: 29, slots: [{step: 1, joint: l_hip_pitch}, {step: 1, joint: r_hip_pitch}]}
    - {name: push_knee, low: -6, high: 70, slots: [{step: 1, joint: l_knee}, {step: 1, joint: r_knee}]}
    - {name: push_ankle, low: -50, high: 40, slots: [{step: 1, joint: l_ankle_pitch}, {step: 1, joint: r_ankle_pitch}]}
    - {name: push_s, low: 0.03, high: 0.3, slots: [{step: 1, time: move_s}]}
    - {name: tuck_hip, low: -100, high: -10, slots: [{step: 2, joint: l_hip_pitch}, {step: 2, joint: r_hip_pitch}]}
    - {name: tuck_knee, low: 20, high: 130, slots: [{step: 2, joint: l_knee}, {step: 2, joint: r_knee}]}
    - {name: tuck_ankle, low: -72, high: 10, slots: [{step: 2, joint: l_ankle_pitch}, {step: 2, joint: r_ankle_pitch}]}
    - {name: tuck_s, low: 0.03, high: 0.3, slots: [{step: 2, time: move_s}]}
    - {name: land_s, low: 0.2, high: 0.8, slots: [{step: 3, time: move_s}]}
    - {name: land_pause_s, low: 0.0, high: 0.6, slots: [{step: 3, time: pause_s}]}
