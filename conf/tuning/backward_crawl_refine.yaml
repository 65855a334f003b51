# Second stage of the backward crawl's robust tuning: refine the first stage's best page
# (conf/tuning/backward_crawl.yaml, put into the library with --into) with a narrower search
# and 4x the weight on airborne ticks (the first stage left 0.2-0.6 % of the ticks airborne
# in every evaluation world):
#   python -m locomo.tuning.pages conf/tuning/backward_crawl.yaml --workers 2 --out s1.yaml \
#       --into conf/motion/pages/darwin_op.yaml
#   python -m locomo.tuning.pages conf/tuning/backward_crawl_refine.yaml --workers 2 --out s2.yaml
# Compute: 16 x 3 + 1 candidates x 7 worlds = 343 rollouts, ~12 min on --workers 2.
# Since session 7 the entry to_back_crawl ends with a slow settle down to the trot's height
# (its comment in the library), so this search now starts one settle later than when the
# committed page was tuned; the page itself was kept (docs/paper2.md, "Re-deriving the pages").
# Session 9: the objective and the plant_s bound as conf/tuning/backward_crawl.yaml (force over
# every physics step, 4.5 BW limit; plant_s up to 1.2 s).
mode: backward_crawl
cycles: 4
hold_s: 0.5
overrides: ["+experiment=paper2"]
aggregate: quantile
quantile: 0.25
search: {population: 16, elite: 4, iterations: 3, seed: 1, init_sigma_fraction: 0.08}
objective: {displacement: 4.0, displacement_cap_m: 0.13, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 4.5, impacts: 0.05,
            force_every_step: true, airborne: 40.0, chatter: 0.05,
            max_hand_touchdowns: 2.0, unsupported: 0.5, pinned: 0.02}
tune:
  page: backward_crawl
  mirror_steps: {2: 0, 3: 1}
  params:
    - {name: swing_shoulder, low: -100, high: -30, slots: [{step: 0, joint: l_shoulder_pitch}]}
    - {name: swing_elbow, low: -90, high: 0, slots: [{step: 0, joint: l_elbow}]}
    - {name: stance_shoulder, low: -150, high: -80, slots: [{step: 0, joint: r_shoulder_pitch}]}
    - {name: swing_hip, low: -100, high: -30, slots: [{step: 0, joint: r_hip_pitch}]}
    - {name: swing_knee, low: 10, high: 120, slots: [{step: 0, joint: r_knee}]}
    - {name: swing_ankle, low: -72, high: 30, slots: [{step: 0, joint: r_ankle_pitch}]}
    - {name: stance_hip, low: -100, high: -60, slots: [{step: 0, joint: l_hip_pitch}]}
    - {name: stance_knee, low: 0, high: 90, slots: [{step: 0, joint: l_knee}]}
    - {name: stance_ankle, low: -72, high: 30, slots: [{step: 0, joint: l_ankle_pitch}]}
    - {name: plant_elbow, low: -40, high: 0, slots: [{step: 1, joint: l_elbow}]}
    - {name: plant_knee, low: 0, high: 90, slots: [{step: 1, joint: r_knee}]}
    - {name: plant_ankle, low: -72, high: 30, slots: [{step: 1, joint: r_ankle_pitch}]}
    - {name: push_s, low: 0.12, high: 0.6, slots: [{step: 0, time: move_s}]}
    - {name: plant_s, low: 0.04, high: 1.2, slots: [{step: 1, time: move_s}]}
