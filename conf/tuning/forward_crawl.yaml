# Re-derive the forward_crawl page (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/forward_crawl.yaml --workers 2 --out best.yaml
# Cross-entropy search over the trot's first half (steps 0-2: swing, approach, touch); steps
# 3-5 are its mirror. The touchdown has its own two steps (issue 15, soft landings): an
# approach that brings the swing hand and foot near the floor, then a touch whose time sets
# how fast they meet it. Angles in deg, times in s. Scored on 4 cycles from the crawl pose
# reached by to_crawl, in the nominal world and the 6 worlds of the perturbation suite's
# acceptance set (never its evaluation set); a candidate's score is the mean of its 7 worlds'
# scores (the mean, not a low quantile: a force peak in any world must cost).
# Objective: 4 x displacement per cycle (m) up to 0.25 m (0.55 BL: the paper's ~0.5 BL with a
# margin; faster earns nothing), 0.05 per body weight of peak floor force above 4 BW and 0.2
# per cycle tick above 4 BW per cycle (`impacts`: the peak is one sampled tick, the count is
# the smoother signal; 4 BW leaves a margin under issue 15's 6 BW for the finer steps of the
# evaluation set, whose impacts sample higher), 10 x the share of airborne cycle ticks, 0.05
# per hand touchdown per hand and cycle above 2, 0.5 x the share of ticks without a hand and a
# foot on the floor, 0.02 per parameter pinned at a bound.
# Start (docs/paper2.md, "Re-deriving the pages"): the robust page of commit 0843954 bounded
# on the legs with the arms nearly still (shoulders -84/-79) and its hands hopping, and the body
# fell onto a bent-elbow hand (10.5 BW); a first search from it with this objective (16 x 5,
# sigma 0.3) found nothing better in 3 iterations (~8 min each, load ~6) and was stopped.
# Probes on the nominal world and the acceptance set (not scripted) then gave the start: the
# arms sweep like the legs (swing shoulder -115, stance -70) and the push is slower (0.35 s),
# the touch 0.15 s: nominal peak 4.3 BW, acceptance worlds 3.9-8.6 BW. A search from that
# start (16 x 3, sigma 0.15) found nothing better in 2 iterations (best = the start, score
# 0.350 as the mean over the 7 worlds; elite mean 0.07, then 0.26; ~7-11 min per iteration
# at load 8-10) and was stopped for the deadline; the start is the committed page.
# Bounds: hip pitch -100, ankle pitch -72 (the limit both readings of the Robotis tables
# allow, tests/motions/test_motions_page_library.py) and elbow 0 (straight) are joint limits
# and hold.
mode: forward_crawl
cycles: 4
hold_s: 0.5
overrides: ["+experiment=paper2"]
aggregate: mean
search: {population: 16, elite: 4, iterations: 3, seed: 0, init_sigma_fraction: 0.15}
objective: {displacement: 4.0, displacement_cap_m: 0.25, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 4.0, impacts: 0.2, airborne: 10.0,
            chatter: 0.05, max_hand_touchdowns: 2.0, unsupported: 0.5, pinned: 0.02}
tune:
  page: forward_crawl
  mirror_steps: {3: 0, 4: 1, 5: 2}
  params:
    - {name: swing_shoulder, low: -150, high: -40, slots: [{step: 0, joint: l_shoulder_pitch}]}
    - {name: swing_elbow, low: -90, high: 0, slots: [{step: 0, joint: l_elbow}]}
    - {name: stance_shoulder, low: -100, high: -30, slots: [{step: 0, joint: r_shoulder_pitch}]}
    - {name: swing_hip, low: -100, high: -60, slots: [{step: 0, joint: r_hip_pitch}]}
    - {name: swing_knee, low: 10, high: 120, slots: [{step: 0, joint: r_knee}]}
    - {name: swing_ankle, low: -72, high: 30, slots: [{step: 0, joint: r_ankle_pitch}]}
    - {name: stance_hip, low: -100, high: -30, slots: [{step: 0, joint: l_hip_pitch}]}
    - {name: stance_knee, low: 0, high: 90, slots: [{step: 0, joint: l_knee}]}
    - {name: stance_ankle, low: -72, high: 30, slots: [{step: 0, joint: l_ankle_pitch}]}
    - {name: approach_elbow, low: -90, high: 0, slots: [{step: 1, joint: l_elbow}]}
    - {name: approach_knee, low: 0, high: 120, slots: [{step: 1, joint: r_knee}]}
    - {name: approach_ankle, low: -72, high: 30, slots: [{step: 1, joint: r_ankle_pitch}]}
    - {name: plant_elbow, low: -40, high: 0, slots: [{step: 2, joint: l_elbow}]}
    - {name: plant_knee, low: 0, high: 90, slots: [{step: 2, joint: r_knee}]}
    - {name: plant_ankle, low: -72, high: 30, slots: [{step: 2, joint: r_ankle_pitch}]}
    - {name: push_s, low: 0.12, high: 0.6, slots: [{step: 0, time: move_s}]}
    - {name: approach_s, low: 0.03, high: 0.2, slots: [{step: 1, time: move_s}]}
    - {name: touch_s, low: 0.04, high: 0.3, slots: [{step: 2, time: move_s}]}
