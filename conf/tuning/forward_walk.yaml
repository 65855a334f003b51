# Re-derive the forward_walk page (conf/motion/pages/darwin_op.yaml), the 4-beat forward crawl:
#   python -m locomo.tuning.pages conf/tuning/forward_walk.yaml --workers 2 --out best.yaml
# A lateral-sequence walk on hands and feet (left foot, left hand, right foot, right hand; one
# limb in the air at a time, the three others on the floor), played from the crawl pose by
# to_crawl_walk: Table I's forward crawl in session 8, played by the overrides below since the
# pitched trot took over (session 9, conf/tuning/forward_pitched_trot.yaml; the trot is
# conf/tuning/forward_crawl.yaml). 7 keyframes (a page holds at most
# 7 steps): limb j lifts at keyframe 2j and plants at 2j+1; the right hand plants at keyframe 0
# of the next pass, so step 0 is the one step with two limbs in the air (right hand down, left
# foot up: a diagonal pair). In stance a limb's phase p falls from +1 (planted, front) to -1
# over the five keyframes after its plant; every slot is centre + phase-weighted amplitude
# (`add` slots, locomo/tuning/params.py). Legs: the stance profile is the inverse kinematics of
# the foot (ankle axis) 130 mm below the hip and 101 +- 25 mm behind it with the sole parallel
# to the trunk (thigh 93, calf 93 mm), scaled by leg_stride; at most ~50 mm of foot travel per
# stance at this height within the hip's -100 deg Robotis limit, which bounds the speed
# (docs/paper2.md). Sway: shoulder and ankle rolls follow cos/sin of the keyframe's phase.
# Angles in deg, times in s. Scored on 4 cycles, in the nominal world and the 6 worlds of the
# perturbation suite's acceptance set (never its evaluation set); a candidate's score is the
# 25 % quantile of its 7 worlds' scores. Objective as conf/tuning/forward_crawl.yaml (issue 15).
# Compute: population 12, elite 3, 3 iterations, sigma 0.2 of each range (the brief's small
# search): 37 candidates x 7 worlds + 7 = 266 rollouts of ~4-7 s of a core each; 19.5 min of
# wall time on --workers 2 at load 4-7 (session 8, 16:19-16:39 UTC). Best score 0.366 (the
# draft's 7 worlds: 0.04-0.30), found in iteration 1; ankle_centre pinned at its -70 bound,
# which keeps the stance ankle (centre + stride x -1.0 at phase 0.6) inside the -72 limit.
# Bounds keep every keyframe inside the Robotis joint limits (hip pitch >= -100, ankle pitch
# >= -72, knee <= 130) for every value in the box.
mode: forward_crawl
cycles: 4
hold_s: 0.5
# The forward_crawl mode plays the pitched trot since session 9 (conf/tuning/forward_pitched_trot.yaml);
# these overrides play the 4-beat walk again.
overrides: ["+experiment=paper2", "motion.modes.forward_crawl.pages=[walk_ready,to_crawl_walk]",
            "motion.modes.forward_crawl.cycle_page=forward_walk"]
aggregate: quantile
quantile: 0.25
search: {population: 12, elite: 3, iterations: 3, seed: 0, init_sigma_fraction: 0.2}
objective: {displacement: 4.0, displacement_cap_m: 0.25, lateral: 0.5, fall: 1.0,
            lost_posture: 1.0, force: 0.05, max_force_bw: 6.0, airborne: 10.0, chatter: 0.05,
            max_hand_touchdowns: 2.0, unsupported: 0.5, pinned: 0.02}
tune:
  page: forward_walk
  params:
    - name: arm_centre
      low: -130
      high: -60
      slots:
        - {step: 0, joint: l_shoulder_pitch}
        - {step: 0, joint: r_shoulder_pitch}
        - {step: 1, joint: l_shoulder_pitch}
        - {step: 1, joint: r_shoulder_pitch}
        - {step: 2, joint: l_shoulder_pitch}
        - {step: 2, joint: r_shoulder_pitch}
        - {step: 3, joint: l_shoulder_pitch}
        - {step: 3, joint: r_shoulder_pitch}
        - {step: 4, joint: l_shoulder_pitch}
        - {step: 4, joint: r_shoulder_pitch}
        - {step: 5, joint: l_shoulder_pitch}
        - {step: 5, joint: r_shoulder_pitch}
        - {step: 6, joint: l_shoulder_pitch}
        - {step: 6, joint: r_shoulder_pitch}
    - name: arm_reach
      low: 0
      high: 40
      slots:
        - {step: 0, joint: l_shoulder_pitch, scale: 0.6, add: true}
        - {step: 0, joint: r_shoulder_pitch, scale: -1.0, add: true}
        - {step: 1, joint: l_shoulder_pitch, add: true}
        - {step: 1, joint: r_shoulder_pitch, scale: -0.6, add: true}
        - {step: 2, joint: r_shoulder_pitch, scale: -0.2, add: true}
        - {step: 3, joint: l_shoulder_pitch, scale: -1.0, add: true}
        - {step: 3, joint: r_shoulder_pitch, scale: 0.2, add: true}
        - {step: 4, joint: l_shoulder_pitch, scale: -0.6, add: true}
        - {step: 4, joint: r_shoulder_pitch, scale: 0.6, add: true}
        - {step: 5, joint: l_shoulder_pitch, scale: -0.2, add: true}
        - {step: 5, joint: r_shoulder_pitch, add: true}
        - {step: 6, joint: l_shoulder_pitch, scale: 0.2, add: true}
    - name: lift_elbow
      low: -90
      high: 0
      slots:
        - {step: 2, joint: l_elbow}
        - {step: 6, joint: r_elbow}
    - name: hip_centre
      low: -84
      high: -60
      slots:
        - {step: 0, joint: l_hip_pitch}
        - {step: 0, joint: r_hip_pitch}
        - {step: 1, joint: l_hip_pitch}
        - {step: 1, joint: r_hip_pitch}
        - {step: 2, joint: l_hip_pitch}
        - {step: 2, joint: r_hip_pitch}
        - {step: 3, joint: l_hip_pitch}
        - {step: 3, joint: r_hip_pitch}
        - {step: 4, joint: l_hip_pitch}
        - {step: 4, joint: r_hip_pitch}
        - {step: 5, joint: l_hip_pitch}
        - {step: 5, joint: r_hip_pitch}
        - {step: 6, joint: l_hip_pitch}
        - {step: 6, joint: r_hip_pitch}
    - name: knee_centre
      low: 30
      high: 80
      slots:
        - {step: 0, joint: l_knee}
        - {step: 0, joint: r_knee}
        - {step: 1, joint: l_knee}
        - {step: 1, joint: r_knee}
        - {step: 2, joint: l_knee}
        - {step: 2, joint: r_knee}
        - {step: 3, joint: l_knee}
        - {step: 3, joint: r_knee}
        - {step: 4, joint: l_knee}
        - {step: 4, joint: r_knee}
        - {step: 5, joint: l_knee}
        - {step: 5, joint: r_knee}
        - {step: 6, joint: l_knee}
        - {step: 6, joint: r_knee}
    - name: ankle_centre
      low: -70
      high: -30
      slots:
        - {step: 0, joint: l_ankle_pitch}
        - {step: 0, joint: r_ankle_pitch}
        - {step: 1, joint: l_ankle_pitch}
        - {step: 1, joint: r_ankle_pitch}
        - {step: 2, joint: l_ankle_pitch}
        - {step: 2, joint: r_ankle_pitch}
        - {step: 3, joint: l_ankle_pitch}
        - {step: 3, joint: r_ankle_pitch}
        - {step: 4, joint: l_ankle_pitch}
        - {step: 4, joint: r_ankle_pitch}
        - {step: 5, joint: l_ankle_pitch}
        - {step: 5, joint: r_ankle_pitch}
        - {step: 6, joint: l_ankle_pitch}
        - {step: 6, joint: r_ankle_pitch}
    - name: leg_stride
      low: 0.3
      high: 1.0
      slots:
        - {step: 0, joint: r_hip_pitch, scale: -3.3364, add: true}
        - {step: 0, joint: r_knee, scale: 3.8728, add: true}
        - {step: 0, joint: r_ankle_pitch, scale: -0.5364, add: true}
        - {step: 1, joint: l_hip_pitch, scale: -15.7371, add: true}
        - {step: 1, joint: l_knee, scale: 16.4077, add: true}
        - {step: 1, joint: l_ankle_pitch, scale: -0.6706, add: true}
        - {step: 1, joint: r_hip_pitch, scale: 3.486, add: true}
        - {step: 1, joint: r_knee, scale: -4.2745, add: true}
        - {step: 1, joint: r_ankle_pitch, scale: 0.7884, add: true}
        - {step: 2, joint: l_hip_pitch, scale: -9.6873, add: true}
        - {step: 2, joint: l_knee, scale: 10.6581, add: true}
        - {step: 2, joint: l_ankle_pitch, scale: -0.9707, add: true}
        - {step: 2, joint: r_hip_pitch, scale: 11.1453, add: true}
        - {step: 2, joint: r_knee, scale: -14.494, add: true}
        - {step: 2, joint: r_ankle_pitch, scale: 3.3487, add: true}
        - {step: 3, joint: l_hip_pitch, scale: -3.3364, add: true}
        - {step: 3, joint: l_knee, scale: 3.8728, add: true}
        - {step: 3, joint: l_ankle_pitch, scale: -0.5364, add: true}
        - {step: 3, joint: r_hip_pitch, scale: 20.7402, add: true}
        - {step: 3, joint: r_knee, scale: -28.9596, add: true}
        - {step: 3, joint: r_ankle_pitch, scale: 8.2194, add: true}
        - {step: 4, joint: l_hip_pitch, scale: 3.486, add: true}
        - {step: 4, joint: l_knee, scale: -4.2745, add: true}
        - {step: 4, joint: l_ankle_pitch, scale: 0.7884, add: true}
        - {step: 5, joint: l_hip_pitch, scale: 11.1453, add: true}
        - {step: 5, joint: l_knee, scale: -14.494, add: true}
        - {step: 5, joint: l_ankle_pitch, scale: 3.3487, add: true}
        - {step: 5, joint: r_hip_pitch, scale: -15.7371, add: true}
        - {step: 5, joint: r_knee, scale: 16.4077, add: true}
        - {step: 5, joint: r_ankle_pitch, scale: -0.6706, add: true}
        - {step: 6, joint: l_hip_pitch, scale: 20.7402, add: true}
        - {step: 6, joint: l_knee, scale: -28.9596, add: true}
        - {step: 6, joint: l_ankle_pitch, scale: 8.2194, add: true}
        - {step: 6, joint: r_hip_pitch, scale: -9.6873, add: true}
        - {step: 6, joint: r_knee, scale: 10.6581, add: true}
        - {step: 6, joint: r_ankle_pitch, scale: -0.9707, add: true}
    - name: lift_knee
      low: 0
      high: 30
      slots:
        - {step: 0, joint: l_knee, add: true}
        - {step: 4, joint: r_knee, add: true}
    - name: lift_s
      low: 0.08
      high: 0.4
      slots:
        - {step: 2, time: move_s}
        - {step: 4, time: move_s}
        - {step: 6, time: move_s}
    - name: plant_s
      low: 0.05
      high: 0.3
      slots:
        - {step: 1, time: move_s}
        - {step: 3, time: move_s}
        - {step: 5, time: move_s}
    - name: swap_s
      low: 0.05
      high: 0.3
      slots:
        - {step: 0, time: move_s}
    - name: arm_spread
      low: 0
      high: 30
      slots:
        - {step: 0, joint: l_shoulder_roll}
        - {step: 0, joint: r_shoulder_roll, scale: -1.0}
        - {step: 1, joint: l_shoulder_roll}
        - {step: 1, joint: r_shoulder_roll, scale: -1.0}
        - {step: 2, joint: l_shoulder_roll}
        - {step: 2, joint: r_shoulder_roll, scale: -1.0}
        - {step: 3, joint: l_shoulder_roll}
        - {step: 3, joint: r_shoulder_roll, scale: -1.0}
        - {step: 4, joint: l_shoulder_roll}
        - {step: 4, joint: r_shoulder_roll, scale: -1.0}
        - {step: 5, joint: l_shoulder_roll}
        - {step: 5, joint: r_shoulder_roll, scale: -1.0}
        - {step: 6, joint: l_shoulder_roll}
        - {step: 6, joint: r_shoulder_roll, scale: -1.0}
    - name: arm_sway_cos
      low: -15
      high: 15
      slots:
        - {step: 0, joint: l_shoulder_roll, add: true}
        - {step: 0, joint: r_shoulder_roll, add: true}
        - {step: 1, joint: l_shoulder_roll, scale: 0.6235, add: true}
        - {step: 1, joint: r_shoulder_roll, scale: 0.6235, add: true}
        - {step: 2, joint: l_shoulder_roll, scale: -0.2225, add: true}
        - {step: 2, joint: r_shoulder_roll, scale: -0.2225, add: true}
        - {step: 3, joint: l_shoulder_roll, scale: -0.901, add: true}
        - {step: 3, joint: r_shoulder_roll, scale: -0.901, add: true}
        - {step: 4, joint: l_shoulder_roll, scale: -0.901, add: true}
        - {step: 4, joint: r_shoulder_roll, scale: -0.901, add: true}
        - {step: 5, joint: l_shoulder_roll, scale: -0.2225, add: true}
        - {step: 5, joint: r_shoulder_roll, scale: -0.2225, add: true}
        - {step: 6, joint: l_shoulder_roll, scale: 0.6235, add: true}
        - {step: 6, joint: r_shoulder_roll, scale: 0.6235, add: true}
    - name: arm_sway_sin
      low: -15
      high: 15
      slots:
        - {step: 0, joint: l_shoulder_roll, scale: 0.0, add: true}
        - {step: 0, joint: r_shoulder_roll, scale: 0.0, add: true}
        - {step: 1, joint: l_shoulder_roll, scale: 0.7818, add: true}
        - {step: 1, joint: r_shoulder_roll, scale: 0.7818, add: true}
        - {step: 2, joint: l_shoulder_roll, scale: 0.9749, add: true}
        - {step: 2, joint: r_shoulder_roll, scale: 0.9749, add: true}
        - {step: 3, joint: l_shoulder_roll, scale: 0.4339, add: true}
        - {step: 3, joint: r_shoulder_roll, scale: 0.4339, add: true}
        - {step: 4, joint: l_shoulder_roll, scale: -0.4339, add: true}
        - {step: 4, joint: r_shoulder_roll, scale: -0.4339, add: true}
        - {step: 5, joint: l_shoulder_roll, scale: -0.9749, add: true}
        - {step: 5, joint: r_shoulder_roll, scale: -0.9749, add: true}
        - {step: 6, joint: l_shoulder_roll, scale: -0.7818, add: true}
        - {step: 6, joint: r_shoulder_roll, scale: -0.7818, add: true}
    - name: leg_sway_cos
      low: -15
      high: 15
      slots:
        - {step: 0, joint: l_ankle_roll}
        - {step: 0, joint: r_ankle_roll}
        - {step: 1, joint: l_ankle_roll, scale: 0.6235}
        - {step: 1, joint: r_ankle_roll, scale: 0.6235}
        - {step: 2, joint: l_ankle_roll, scale: -0.2225}
        - {step: 2, joint: r_ankle_roll, scale: -0.2225}
        - {step: 3, joint: l_ankle_roll, scale: -0.901}
        - {step: 3, joint: r_ankle_roll, scale: -0.901}
        - {step: 4, joint: l_ankle_roll, scale: -0.901}
        - {step: 4, joint: r_ankle_roll, scale: -0.901}
        - {step: 5, joint: l_ankle_roll, scale: -0.2225}
        - {step: 5, joint: r_ankle_roll, scale: -0.2225}
        - {step: 6, joint: l_ankle_roll, scale: 0.6235}
        - {step: 6, joint: r_ankle_roll, scale: 0.6235}
    - name: leg_sway_sin
      low: -15
      high: 15
      slots:
        - {step: 0, joint: l_ankle_roll, scale: 0.0, add: true}
        - {step: 0, joint: r_ankle_roll, scale: 0.0, add: true}
        - {step: 1, joint: l_ankle_roll, scale: 0.7818, add: true}
        - {step: 1, joint: r_ankle_roll, scale: 0.7818, add: true}
        - {step: 2, joint: l_ankle_roll, scale: 0.9749, add: true}
        - {step: 2, joint: r_ankle_roll, scale: 0.9749, add: true}
        - {step: 3, joint: l_ankle_roll, scale: 0.4339, add: true}
        - {step: 3, joint: r_ankle_roll, scale: 0.4339, add: true}
        - {step: 4, joint: l_ankle_roll, scale: -0.4339, add: true}
        - {step: 4, joint: r_ankle_roll, scale: -0.4339, add: true}
        - {step: 5, joint: l_ankle_roll, scale: -0.9749, add: true}
        - {step: 5, joint: r_ankle_roll, scale: -0.9749, add: true}
        - {step: 6, joint: l_ankle_roll, scale: -0.7818, add: true}
        - {step: 6, joint: r_ankle_roll, scale: -0.7818, add: true}
