# Re-derive get_up_prone (get up from lying face down; conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/get_up_prone.yaml --workers 2 --out best.yaml
# The page's steps (arms out sideways, turn down, swing in = push-up, pike, crawl pose) are
# the hand-made design; the search refines the push-up and the pike. Scored on the pose at the
# end of its whole chain (crawl_to_squat, squat_push, stand): standing (trunk upright, COM at
# standing height), with shaping terms for the trunk's up axis, the COM height and the
# highest upright COM reached on the way.
# Robust (issue 15, after the forearm-end hands): scored in the nominal world and the 6
# acceptance worlds of conf/perturbations/default.yaml (never the evaluation set), a candidate's
# score the 25 % quantile of its 7 worlds'. On 2026-12-18 (run
# runs/2026-12-18/getup_prone_robust.log, warm-started from the page of commit 94aa1fd) the page
# already scored 4.81-4.82 (standing) in all 7 worlds, mass x1.03 / torque x0.93 included, yet
# falls held out at torque x0.9; a candidate took 7-11 s per world (getup_prone_time1.log); the search was
# stopped after iteration 1 (7 + 70 rollouts, 24 min on --workers 2 at load 6-9): best 4.8149,
# which held out also stands in 7 of 8 and falls at torque x0.9, so the page was kept. The
# acceptance worlds do not see the torque margin this get-up lacks.
mode: get_up_prone
group: basics
cycles: 1
hold_s: 1.0
overrides: ["+experiment=paper2"]
aggregate: quantile
quantile: 0.25
search: {population: 10, elite: 3, iterations: 3, seed: 0, init_sigma_fraction: 0.15}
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
