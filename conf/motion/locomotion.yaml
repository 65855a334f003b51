# Paper 2 (DARwIn-OP multi-modal locomotion): the CPG walk runs (walk.yaml: the robot's walking
# defaults and page library, forward/turn/strafe), a phase-kicked walk, the Table I modes and
# the basic pages that the `locomote` stage executes and measures (schema:
# locomo.motions.locomotion). A robot without a piece its runs need stops at start.
defaults:
  - walk@_here_
  - _self_

name: locomotion

walk_runs:
  # Eq. 1's coupling at work: 4 s into a forward walk the left leg's stride and lift jump a
  # quarter cycle ahead, the sway falls behind; the metrics say how fast the phases re-lock.
  phase_kick:
    x_amp: 1.0
    duration_s: 8.0
    stop_s: 2.0
    zmp_action: slow
    phase_kick_s: 4.0
    phase_kick_deg: {l_leg: 90, l_lift: 90, sway: -45}

# Table I's modes (+ the forward hop): pages played in order from the standing posture; each
# page runs to the end of its next-chain, which includes the way back to standing (judged by
# ended_standing / time_to_stand_s). `cycle_page` passes are the measured cycles.
modes:
  # the pitched walking trot since session 9 (docs/paper2.md); the 4-beat walk (forward_walk)
  # and the trot (forward_crawl) are kept in the library, played by overrides only
  forward_crawl:
    pages: [walk_ready, to_pitch_trot]
    cycle_page: pitched_trot
    cycles: 6
    posture: crawl
    direction: 1
  backward_crawl:
    pages: [walk_ready, to_back_crawl]
    cycle_page: backward_crawl
    cycles: 6
    posture: crawl
    direction: -1
  handstand:
    pages: [walk_ready, to_handstand]
    cycle_page: handstand
    cycles: 5
    posture: inverted
    direction: 1
  in_place_hop:
    pages: [walk_ready, in_place_hop]
    cycle_page: in_place_hop
    cycles: 6
    posture: hop
    direction: 1
  forward_hop:
    pages: [walk_ready, forward_hop]
    cycle_page: forward_hop
    cycles: 6
    posture: hop
    direction: 1

# Table I robust: every mode and basic also runs in these worlds of the perturbation suite's
# evaluation set (null: all of perturbations.evaluation; []: none, e.g. in short tests).
robust_perturbations: null

# The other pages of the library, each judged by whether it ends standing.
basics:
  sit_stand:
    pages: [walk_ready, sit, stand]
  get_up_prone:
    pages: [get_up_prone]
    start_posture: prone
  get_up_supine:
    pages: [get_up_supine]
    start_posture: supine

# The real robot's own pages (issue 15 item 5): sequences of the stock DARwIn-OP motion file
# (../shared/reference/robotis/motion_4096.bin, imported as Robotis loads it), played as
# Robotis plays them (the slopes' P gains, the ramps) and judged like the basics: single shot,
# and (`recover`) followed by Robotis' get-up loop, the demo's StatusCheck, which runs on every
# main-loop iteration (motion.recovery: `f up` / `b up` while the fall flag says fallen).
# The single shots are locomo.motions.play.STOCK_SEQUENCES (the play CLI's and the docs
# scripts' names). The loop acts only on the fall flag, so walkready and sit down -> stand up,
# which never set it (they start and end standing), run single shot only: with the loop they
# repeat their single shot tick for tick (run runs/2026-12-18/fallrule_paper2).
# motion.stock_runs=false leaves every stock run out (e.g. without the stock file).
stock_runs: true
stock:
  walkready: {pages: [walkready]}
  sit_down_stand_up: {pages: [sit down, stand up]}
  f_up: {pages: [f up], start_posture: prone}
  b_up: {pages: [b up], start_posture: supine}
  f_up_recover: {pages: [f up], start_posture: prone, recover: true}
  b_up_recover: {pages: [b up], start_posture: supine, recover: true}
