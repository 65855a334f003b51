# Re-derive squat_push, the throw from hands and feet back onto the feet that ends the crawls
# and the prone get-up (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/squat_push.yaml --workers 2 --out best.yaml
# Scored from the state each run reaches squat_push in (after the crawl cycles, or the prone
# get-up's push-up), the mean over the runs, on the pose at the end of the following stand page:
# standing, with the trunk's up axis and the COM height as shaping terms.
runs: [modes.forward_crawl, modes.backward_crawl, basics.get_up_prone]
combine: mean
cycles: 2
hold_s: 1.0
overrides: ["+experiment=paper2"]
search: {population: 12, elite: 3, iterations: 6, seed: 0, init_sigma_fraction: 0.15}
objective: {ended_standing: 2.0, final_up: 1.0, final_height: 1.0, fall: 0.0}
tune:
  page: squat_push
  params:
    - {name: push_shoulder, low: -160, high: -70, slots: [{step: 0, joint: l_shoulder_pitch}, {step: 0, joint: r_shoulder_pitch}]}
    - {name: push_ankle, low: -72, high: -50, slots: [{step: 0, joint: l_ankle_pitch}, {step: 0, joint: r_ankle_pitch}]}
    - {name: push_hip, low: -100, high: -80, slots: [{step: 0, joint: l_hip_pitch}, {step: 0, joint: r_hip_pitch}]}
    - {name: push_s, low: 0.06, high: 0.4, slots: [{step: 0, time: move_s}]}
    - {name: lift_shoulder, low: -60, high: 40, slots: [{step: 1, joint: l_shoulder_pitch}, {step: 1, joint: r_shoulder_pitch}]}
    - {name: lift_elbow, low: -90, high: 0, slots: [{step: 1, joint: l_elbow}, {step: 1, joint: r_elbow}]}
    - {name: lift_s, low: 0.1, high: 0.6, slots: [{step: 1, time: move_s}]}
    - {name: squat_hip, low: -100, high: -50, slots: [{step: 2, joint: l_hip_pitch}, {step: 2, joint: r_hip_pitch}]}
    - {name: squat_ankle, low: -72, high: -45, slots: [{step: 2, joint: l_ankle_pitch}, {step: 2, joint: r_ankle_pitch}]}
    - {name: squat_s, low: 0.3, high: 1.5, slots: [{step: 2, time: move_s}]}
