# Re-derive the forward_crawl page (conf/motion/pages/darwin_op.yaml):
#   python -m locomo.tuning.pages conf/tuning/forward_crawl.yaml --workers 2 --out best.yaml
# Cross-entropy search over the trot's first half (steps 0-1); steps 2-3 are its mirror.
# Angles in deg, times in s. Scored on 4 cycles from the crawl pose reached by to_crawl, in the
# nominal world and the 6 worlds of the perturbation suite's acceptance set (never its
# evaluation set); a candidate's score is the 25 % quantile of its 7 worlds' scores.
# Objective (issue 15): 4 x displacement per cycle (m) up to 0.25 m (0.55 BL: the paper's
# ~0.5 BL with a margin for the perturbed worlds; faster earns nothing), and penalties for a
# bound: 0.05 per body weight of peak floor force above 6 BW, 10 x the share of airborne cycle
# ticks (1 % costs as much as 0.025 m/cycle), 0.05 per hand touchdown per hand and cycle above
# 2 (chattering),
# 0.5 x the share of ticks without a hand and a foot on the floor (the old page: 74 %; a bound
# on the legs), 0.02 per parameter pinned at a bound.
# Compute (issue 15 item 1): one candidate in one world ~0.9 s of a core (1.2 s at the 0.67
# step), ~6.7 s over the 7 worlds; 16 x 5 + 1 candidates = 567 rollouts. On --workers 2 of
# the shared machine (load ~7) an iteration (112 rollouts) took ~9.5 min: ~50 min planned;
# the run took 20 min (the load fell to ~1).
# (With weight 1 on the displacement the first iteration's best crawled backwards: the
# penalties outweighed 0.25 m/cycle.)
# Bounds: hip pitch -100, ankle pitch -72 (the limit both readings of the Robotis tables
# allow, tests/motions/test_motions_page_library.py; the model's -80 is looser) and elbow 0
# (straight) are joint limits and hold; the swing shoulder, pinned at -80 by the nominal
# search, may reach -40 (a shorter reach forward); the swing knee's 120 (pinned in one
# iteration) leaves 10 deg below the knee limit for the servo to follow the fold.
# Session 7 (issue 15, soft landings) tried a 6-step page (swing, approach, slower touch; the
# arms sweeping -115/-70, push 0.35 s) with an objective on force over 4 BW and `impacts`;
# that page and config are commit 5e4a067. Held out it peaked lower in most worlds but fell
# at friction x1.25, so this page was kept (docs/paper2.md, "Re-deriving the pages").
mode: forward_crawl
cycles: 4
hold_s: 0.5
# The forward_crawl mode plays the pitched trot since session 9
# (conf/tuning/forward_pitched_trot.yaml; the 4-beat walk in session 8, conf/tuning/forward_walk.yaml);
# these overrides play the trot again.
overrides: ["+experiment=paper2", "motion.modes.forward_crawl.pages=[walk_ready,to_crawl]",
            "motion.modes.forward_crawl.cycle_page=forward_crawl"]
aggregate: quantile
quantile: 0.25
search: {population: 16, elite: 4, iterations: 5, seed: 0, init_sigma_fraction: 0.25}
objective: {displacement: 4.0, displacement_cap_m: 0.25, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 6.0, airborne: 10.0, chatter: 0.05,
            max_hand_touchdowns: 2.0, unsupported: 0.5, pinned: 0.02}
tune:
  page: forward_crawl
  mirror_steps: {2: 0, 3: 1}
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
    - {name: plant_elbow, low: -40, high: 0, slots: [{step: 1, joint: l_elbow}]}
    - {name: plant_knee, low: 0, high: 90, slots: [{step: 1, joint: r_knee}]}
    - {name: plant_ankle, low: -72, high: 30, slots: [{step: 1, joint: r_ankle_pitch}]}
    - {name: push_s, low: 0.12, high: 0.6, slots: [{step: 0, time: move_s}]}
    - {name: plant_s, low: 0.04, high: 0.3, slots: [{step: 1, time: move_s}]}
