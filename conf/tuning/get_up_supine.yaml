# Re-derive get_up_supine (get up from lying face up by sitting up; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/get_up_supine.yaml --out best.yaml
# The steps (sit up, hands behind the hips, knees up, push forward onto the feet, squat) are the
# hand-made design; the search tunes the hands' plant, the tuck and the push. Scored on the pose
# at the end of the whole chain (stand follows): standing, with shaping terms for the trunk's
# up axis, the COM height and the highest upright COM reached on the way.
mode: get_up_supine
group: basics
cycles: 1
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 10, elite: 3, iterations: 4, seed: 0, init_sigma_fraction: 0.25}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, peak_upright: 1.0, fall: 0.0}
tune:
  page: get_up_supine
  params:
    - {name: plant_shoulder, low: 20, high: 60, slots: [{step: 2, joint: l_shoulder_pitch}, {step: 2, joint: r_shoulder_pitch}]}
    - {name: plant_elbow, low: -40, high: 0, slots: [{step: 3, joint: l_elbow}, {step: 3, joint: r_elbow}]}
    - {name: tuck_knee, low: 60, high: 130, slots: [{step: 4, joint: l_knee}, {step: 4, joint: r_knee}]}
    - {name: tuck_ankle, low: -60, high: 0, slots: [{step: 4, joint: l_ankle_pitch}, {step: 4, joint: r_ankle_pitch}]}
    - {name: tuck_hip, low: -100, high: -60, slots: [{step: 4, joint: l_hip_pitch}, {step: 4, joint: r_hip_pitch}]}
    - {name: tuck_s, low: 0.4, high: 1.5, slots: [{step: 4, time: move_s}]}
    - {name: push_shoulder, low: 40, high: 150, slots: [{step: 5, joint: l_shoulder_pitch}, {step: 5, joint: r_shoulder_pitch}]}
    - {name: push_ankle, low: -80, high: -40, slots: [{step: 5, joint: l_ankle_pitch}, {step: 5, joint: r_ankle_pitch}]}
    - {name: push_knee, low: 90, high: 130, slots: [{step: 5, joint: l_knee}, {step: 5, joint: r_knee}]}
    - {name: push_hip, low: -100, high: -60, slots: [{step: 5, joint: l_hip_pitch}, {step: 5, joint: r_hip_pitch}]}
    - {name: push_s, low: 0.15, high: 0.6, slots: [{step: 5, time: move_s}]}
