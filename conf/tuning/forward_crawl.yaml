# Re-derive the forward_crawl page (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/forward_crawl.yaml --workers 2 --out best.yaml
# Cross-entropy search over the trot's first half (steps 0-1); steps 2-3 are its mirror.
# Angles in deg, times in s. Scored on 4 cycles from the crawl pose reached by to_crawl.
mode: forward_crawl
cycles: 4
hold_s: 0.5
overrides: ["+experiment=paper2"]
search: {population: 20, elite: 5, iterations: 12, seed: 0, init_sigma_fraction: 0.25}
objective: {displacement: 1.0, lateral: 0.5, fall: 1.0, lost_posture: 1.0}
tune:
  page: forward_crawl
  mirror_steps: {2: 0, 3: 1}
  params:
    - {name: swing_shoulder, low: -150, high: -80, slots: [{step: 0, joint: l_shoulder_pitch}]}
    - {name: swing_elbow, low: -90, high: 0, slots: [{step: 0, joint: l_elbow}]}
    - {name: stance_shoulder, low: -100, high: -30, slots: [{step: 0, joint: r_shoulder_pitch}]}
    - {name: swing_hip, low: -100, high: -60, slots: [{step: 0, joint: r_hip_pitch}]}
    - {name: swing_knee, low: 10, high: 120, slots: [{step: 0, joint: r_knee}]}
    - {name: swing_ankle, low: -72, high: 30, slots: [{step: 0, joint: r_ankle_pitch}]}
    - {name: stance_hip, low: -100, high: -30, slots: [{step: 0, joint: l_hip_pitch}]}
    - {name: stance_knee, low: 0, high: 90, slots: [{step: 0, joint: l_knee}]}
    - {name: stance_ankle, low: -72, high: 30, slots: [{step: 0, joint: l_ankle_pitch}]}
    - {name: plant_elbow, low: -40, high: 0, slots: [{step: 1, joint: l_elbow}]}
    - {name: plant_knee, low: 0, high: 90, slots: [{step: 1, joint: r_knee}]}
    - {name: plant_ankle, low: -72, high: 30, slots: [{step: 1, joint: r_ankle_pitch}]}
    - {name: push_s, low: 0.12, high: 0.6, slots: [{step: 0, time: move_s}]}
    - {name: plant_s, low: 0.04, high: 0.3, slots: [{step: 1, time: move_s}]}
