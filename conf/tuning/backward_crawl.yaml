# Re-derive the backward_crawl page (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/backward_crawl.yaml --workers 2 --out best.yaml
# Cross-entropy search over the backward trot's first half (steps 0-1); steps 2-3 are its mirror.
# Angles in deg, times in s. Scored on 4 cycles from the crawl pose reached by to_back_crawl,
# in the nominal world and the 6 worlds of the perturbation suite's acceptance set (never its
# evaluation set); a candidate's score is the 25 % quantile of its 7 worlds' scores.
# Objective (issue 15), as conf/tuning/forward_crawl.yaml: 4 x displacement per cycle up to 0.13 m
# (0.29 BL: the paper's ~0.25 BL with a margin; faster earns nothing), 0.05 per BW of peak
# floor force above 6 BW, 10 x the share of airborne ticks, 0.05 per hand touchdown per hand
# and cycle above 2, 0.5 x the share of ticks without a hand and a foot on the floor, 0.02 per
# parameter pinned at a bound. Compute: as the forward crawl's, ~50 min on --workers 2.
# Bounds: hip pitch -100, ankle pitch -72 (the limit both readings of the Robotis tables
# allow, tests/motions/test_motions_page_library.py) and elbow 0 (straight) are joint limits
# and hold.
# Since session 7 the entry to_back_crawl ends with a slow settle down to the trot's height
# (its comment in the library), so this search now starts one settle later than when the
# committed page was tuned; the page itself was kept (docs/paper2.md, "Re-deriving the pages").
# Session 9: the force terms judge every physics step (force_every_step; a stored tick holds
# only its last step, and the page's foot plants spiked to 7.5 BW between the stored ticks
# nominally, 10 BW at the x0.67 step), with a 4.5 BW limit: an impact's peak grows about as
# 1 / physics step (7.5 BW at 1 ms, 10.0 at 0.67 ms), and the evaluation set's 0.5 ms step is
# finer than the acceptance set's, so 4.5 x 0.67 / 0.5 = 6 BW there; impacts 0.05 per tick
# over it per cycle. plant_s was widened from 0.04-0.3 to 0.04-1.2: at 0.237 s the knee
# extended at the MX-28's 5.76 rad/s and slammed the foot down; a slower plant costs time per
# cycle, not distance. The committed push_s and plant_s (0.25, 0.7) were picked on this
# objective from a small grid on the 7 worlds (docs/paper2.md), the keyframe angles kept.
mode: backward_crawl
cycles: 4
hold_s: 0.5
overrides: ["+experiment=paper2"]
aggregate: quantile
quantile: 0.25
search: {population: 16, elite: 4, iterations: 5, seed: 0, init_sigma_fraction: 0.25}
objective: {displacement: 4.0, displacement_cap_m: 0.13, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 4.5, impacts: 0.05,
            force_every_step: true, airborne: 10.0, chatter: 0.05,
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
