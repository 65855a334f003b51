# Re-derive get_up_supine (get up from lying face up; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/get_up_supine.yaml --out best.yaml
# The steps (arms press down + hips flex = legs over onto the shoulders, tuck + arm sweep =
# backward roll onto the front, lie down straight) are the hand-made design; the search tunes
# the roll. Scored on the pose at the end of the whole chain (get_up_prone, crawl_to_squat,
# squat_push, stand): standing, with shaping terms for the trunk's up axis, the COM height and
# the highest upright COM reached on the way; a fall anywhere costs 1.
mode: get_up_supine
group: basics
cycles: 1
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 10, elite: 3, iterations: 4, seed: 0, init_sigma_fraction: 0.15}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, peak_upright: 1.0, fall: 1.0}
tune:
  page: get_up_supine
  params:
    - {name: press_shoulder, low: 30, high: 110, slots: [{step: 0, joint: l_shoulder_pitch}, {step: 0, joint: r_shoulder_pitch}]}
    - {name: legs_over_hip, low: -100, high: -60, slots: [{step: 0, joint: l_hip_pitch}, {step: 0, joint: r_hip_pitch}]}
    - {name: legs_over_s, low: 0.2, high: 0.8, slots: [{step: 0, time: move_s}]}
    - {name: tuck_knee, low: 60, high: 130, slots: [{step: 1, joint: l_knee}, {step: 1, joint: r_knee}]}
    - {name: sweep_shoulder, low: 110, high: 180, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: sweep_s, low: 0.15, high: 0.8, slots: [{step: 1, time: move_s}]}
    - {name: roll_pause_s, low: 0.2, high: 1.0, slots: [{step: 1, time: pause_s}]}
