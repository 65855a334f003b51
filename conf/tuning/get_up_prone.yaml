# Re-derive get_up_prone (get up from lying face down; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/get_up_prone.yaml --workers 2 --out best.yaml
# The page's steps (arms out sideways, turn down, swing in = push-up, pike, crawl pose) are
# the hand-made design; the search refines the push-up and the pike. Scored on the pose at the
# end of its whole chain (crawl_to_squat, squat_push, stand): standing (trunk upright, COM at
# standing height), with shaping terms for the trunk's up axis, the COM height and the
# highest upright COM reached on the way.
mode: get_up_prone
group: basics
cycles: 1
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 12, elite: 3, iterations: 6, seed: 0, init_sigma_fraction: 0.15}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, peak_upright: 1.0, fall: 0.0}
tune:
  page: get_up_prone
  params:
    - {name: arms_out_roll, low: 45, high: 75, slots: [{step: 0, joint: l_shoulder_roll}, {step: 0, joint: r_shoulder_roll, scale: -1}]}
    - {name: head_up, low: -25, high: 0, slots: [{step: 0, joint: head_tilt}]}
    - {name: arms_down_pitch, low: -110, high: -70, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: push_up_roll, low: 0, high: 30, slots: [{step: 2, joint: l_shoulder_roll}, {step: 2, joint: r_shoulder_roll, scale: -1}]}
    - {name: push_up_s, low: 0.4, high: 1.2, slots: [{step: 2, time: move_s}]}
    - {name: pike_hip, low: -100, high: -70, slots: [{step: 3, joint: l_hip_pitch}, {step: 3, joint: r_hip_pitch}]}
    - {name: pike_ankle, low: -72, high: 0, slots: [{step: 3, joint: l_ankle_pitch}, {step: 3, joint: r_ankle_pitch}]}
    - {name: pike_shoulder, low: -140, high: -80, slots: [{step: 3, joint: l_shoulder_pitch}, {step: 3, joint: r_shoulder_pitch}]}
    - {name: pike_s, low: 0.4, high: 1.2, slots: [{step: 3, time: move_s}]}
