# The pitched walking trot (issue 15, session 9; docs/paper2.md, the forward crawl): pages
# to_pitch_trot and pitched_trot at the end of conf/motion/pages/darwin_op.yaml, written by
# docs/scripts/pitched_trot_pages.py from a few gait numbers (trunk pitch and height, stride,
# foot and hand centres, lifts, times) by planar inverse kinematics. Searched by
#   python docs/scripts/pitched_trot_search.py conf/tuning/forward_pitched_trot.yaml --workers 2 KEY=VALUE ...
# (cross-entropy over the gait numbers, its BOUNDS; this file gives the objective, worlds and
# search sizes), judged held out by
#   python -m locomo.tuning.heldout conf/tuning/forward_pitched_trot.yaml --workers 2 --json
# The forward_crawl mode plays these pages through conf/motion/locomotion.yaml (Table I's
# forward crawl since session 9) and through the overrides below. Scored on 4 cycles in the nominal world and the 6
# worlds of the acceptance set, the 25 % quantile of the 7; objective as
# conf/tuning/forward_crawl.yaml but 30 x the airborne share (a crawl has none: 1 % costs as
# much as 0.075 m/cycle).
# Compute (session 9): population 12, elite 3, 3 iterations, sigma 0.2 of each range: 37
# candidates x 7 worlds = 259 rollouts from the start of to_pitch_trot, 23.5 min of wall time
# on --workers 2 at load 8-9; score 0.324 (draft) -> 0.676 (commit e078b3b). The committed page
# (b5c46da) then has six numbers set by hand on the acceptance set (overlap 0.18 s, stride
# 114 mm, foot centre -103 mm, heel roll 19 deg, hand lift 20 mm, plant 0.2 s): the generator
# call in the pages file's comment; held out 0.503-0.507 BL/cycle, a crawl in 9 of 9 worlds.
# Bounds (pitched_trot_search.BOUNDS): the generator refuses a keyframe outside the Robotis
# limits (hip pitch -100, ankle pitch -72 hold: joint limits) or out of the arms' reach.
# The tune block names the cycle page for locomo.tuning.pages' bench; its one parameter (the
# swing time) lets `python -m locomo.tuning.pages` probe the page as it is.
mode: forward_crawl
cycles: 4
hold_s: 0.5
overrides: ["+experiment=paper2", "motion.modes.forward_crawl.pages=[walk_ready,to_pitch_trot]",
            "motion.modes.forward_crawl.cycle_page=pitched_trot"]
aggregate: quantile
quantile: 0.25
search: {population: 12, elite: 3, iterations: 3, seed: 0, init_sigma_fraction: 0.2}
objective: {displacement: 4.0, displacement_cap_m: 0.25, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 6.0, airborne: 30.0, chatter: 0.05,
            max_hand_touchdowns: 2.0, unsupported: 0.5, pinned: 0.02}
tune:
  page: pitched_trot
  params:
    - name: swing_s
      low: 0.1
      high: 0.6
      slots:
        - {step: 0, time: move_s}
        - {step: 2, time: move_s}
