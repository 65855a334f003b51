# Re-derive get_up_supine (get up from lying on the back; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/get_up_supine.yaml --workers 2 --out best.yaml
# Scored on the pose at the end: standing (trunk upright, COM at standing height), with
# shaping terms for the trunk's up axis, the COM height and the highest upright COM reached
# on the way (the end pose alone gives the search no slope). Steps 0-3 are tuned; 4-6 are the
# squat and the stand-up shared with the other pages.
mode: get_up_supine
group: basics
cycles: 1
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 24, elite: 6, iterations: 12, seed: 0, init_sigma_fraction: 0.3}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, peak_upright: 2.0, fall: 0.0}
tune:
  page: get_up_supine
  params:
    - {name: s0_shoulder, low: -180, high: 180, slots: [{step: 0, joint: l_shoulder_pitch}, {step: 0, joint: r_shoulder_pitch}]}
    - {name: s0_elbow, low: -95, high: 0, slots: [{step: 0, joint: l_elbow}, {step: 0, joint: r_elbow}]}
    - {name: s0_hip, low: -100, high: 29, slots: [{step: 0, joint: l_hip_pitch}, {step: 0, joint: r_hip_pitch}]}
    - {name: s0_knee, low: 0, high: 130, slots: [{step: 0, joint: l_knee}, {step: 0, joint: r_knee}]}
    - {name: s0_ankle, low: -72, high: 72, slots: [{step: 0, joint: l_ankle_pitch}, {step: 0, joint: r_ankle_pitch}]}
    - {name: s0_s, low: 0.2, high: 1.2, slots: [{step: 0, time: move_s}]}
    - {name: s1_shoulder, low: -180, high: 180, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: s1_elbow, low: -95, high: 0, slots: [{step: 1, joint: l_elbow}, {step: 1, joint: r_elbow}]}
    - {name: s1_hip, low: -100, high: 29, slots: [{step: 1, joint: l_hip_pitch}, {step: 1, joint: r_hip_pitch}]}
    - {name: s1_knee, low: 0, high: 130, slots: [{step: 1, joint: l_knee}, {step: 1, joint: r_knee}]}
    - {name: s1_ankle, low: -72, high: 72, slots: [{step: 1, joint: l_ankle_pitch}, {step: 1, joint: r_ankle_pitch}]}
    - {name: s1_s, low: 0.2, high: 1.2, slots: [{step: 1, time: move_s}]}
    - {name: s2_shoulder, low: -180, high: 180, slots: [{step: 2, joint: l_shoulder_pitch}, {step: 2, joint: r_shoulder_pitch}]}
    - {name: s2_elbow, low: -95, high: 0, slots: [{step: 2, joint: l_elbow}, {step: 2, joint: r_elbow}]}
    - {name: s2_hip, low: -100, high: 29, slots: [{step: 2, joint: l_hip_pitch}, {step: 2, joint: r_hip_pitch}]}
    - {name: s2_knee, low: 0, high: 130, slots: [{step: 2, joint: l_knee}, {step: 2, joint: r_knee}]}
    - {name: s2_ankle, low: -72, high: 72, slots: [{step: 2, joint: l_ankle_pitch}, {step: 2, joint: r_ankle_pitch}]}
    - {name: s2_s, low: 0.2, high: 1.2, slots: [{step: 2, time: move_s}]}
    - {name: s3_shoulder, low: -180, high: 180, slots: [{step: 3, joint: l_shoulder_pitch}, {step: 3, joint: r_shoulder_pitch}]}
    - {name: s3_elbow, low: -95, high: 0, slots: [{step: 3, joint: l_elbow}, {step: 3, joint: r_elbow}]}
    - {name: s3_hip, low: -100, high: 29, slots: [{step: 3, joint: l_hip_pitch}, {step: 3, joint: r_hip_pitch}]}
    - {name: s3_knee, low: 0, high: 130, slots: [{step: 3, joint: l_knee}, {step: 3, joint: r_knee}]}
    - {name: s3_ankle, low: -72, high: 72, slots: [{step: 3, joint: l_ankle_pitch}, {step: 3, joint: r_ankle_pitch}]}
    - {name: s3_s, low: 0.2, high: 1.2, slots: [{step: 3, time: move_s}]}
