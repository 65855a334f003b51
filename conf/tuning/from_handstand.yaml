# Re-derive from_handstand (the handstand's way back to standing; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/from_handstand.yaml --out best.yaml
# The steps (tuck, elbows straight + arms back = the feet come down, lie down straight) are the
# hand-made design; the search tunes the tuck and the push. Scored on the pose at the end of the
# whole chain (get_up_prone, crawl_to_squat, squat_push, stand): standing, with shaping terms
# for the trunk's up axis, the COM height and the highest upright COM reached on the way; a
# fall anywhere costs 1.
mode: handstand
cycles: 5
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 10, elite: 3, iterations: 4, seed: 0, init_sigma_fraction: 0.15}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, peak_upright: 1.0, fall: 1.0}
tune:
  page: from_handstand
  params:
    - {name: tuck_knee, low: 60, high: 130, slots: [{step: 0, joint: l_knee}, {step: 0, joint: r_knee}]}
    - {name: tuck_ankle, low: -60, high: 30, slots: [{step: 0, joint: l_ankle_pitch}, {step: 0, joint: r_ankle_pitch}]}
    - {name: tuck_s, low: 0.3, high: 1.2, slots: [{step: 0, time: move_s}]}
    - {name: push_shoulder, low: -60, high: 60, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: push_elbow, low: -40, high: 0, slots: [{step: 1, joint: l_elbow}, {step: 1, joint: r_elbow}]}
    - {name: push_s, low: 0.2, high: 1.0, slots: [{step: 1, time: move_s}]}
