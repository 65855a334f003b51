# DARwIn-OP motion pages (paper 2: motion manager, Algorithm 1; locomo.motions.pages).
# Joint angles in degrees in the project convention (pitch about +y: hip flexion < 0, knee
# flexion > 0, ankle dorsiflexion < 0, shoulder pitch < 0 = arm forward/up, elbow < 0 = flexed;
# roll about +x: right-arm/right-leg abduction < 0, left > 0). Zero = standing straight, arms
# hanging down. A step lists only the joints it moves; the others keep their targets.
# move_s: time to reach the step's targets (linear interpolation), pause_s: hold afterwards.
# robotis_page: the slot in motion_4096.bin (Robotis standard numbers where one exists).
# Pages marked "tuned by conf/tuning/<name>.yaml" were derived by a cross-entropy search in
# pybullet (python -m locomo.tuning.pages, docs/paper2.md) from a physically reasoned first
# draft; the others are hand-made. Measured results of every page: docs/paper2.md.
# Alternative locomotion modes (paper 2, Table I) start at the entry page named under `modes`
# and run to the end of their next-chain, which includes the way back to standing: the hops
# land in walk_ready, the crawls go crawl pose -> crawl_to_squat -> squat_push -> stand, the
# handstand presses down onto hands and feet, lies down and gets up as from prone
# (handstand_down, from_handstand).

modes:
  forward_crawl: to_pitch_trot  # since session 9; the walk and the trot are kept, unused
  backward_crawl: to_back_crawl
  handstand: to_handstand
  in_place_hop: in_place_hop
  forward_hop: forward_hop

pages:
  # Standing pose with slightly bent knees, arms a little out, elbows bent: the neutral pose
  # the robot is set to when powered (Robotis page 1).
  init:
    robotis_page: 1
    steps:
      - move_s: 1.0
        joints_deg: &init_pose
          r_shoulder_pitch: 0
          l_shoulder_pitch: 0
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: -30
          l_elbow: -30
          r_hip_yaw: 0
          l_hip_yaw: 0
          r_hip_roll: 0
          l_hip_roll: 0
          r_hip_pitch: -10
          l_hip_pitch: -10
          r_knee: 20
          l_knee: 20
          r_ankle_pitch: -10
          l_ankle_pitch: -10
          r_ankle_roll: 0
          l_ankle_roll: 0
          head_pan: 0
          head_tilt: 0

  # The CPG walker's standing pose (cpg_walk.yaml with the gait envelope at 0): feet 10 mm
  # behind the hips, 2.5 mm wider, legs 20 mm shorter than straight, trunk leaning 13 deg
  # forward (hip pitch offset). Walking starts and ends here (Robotis page 9).
  walk_ready:
    robotis_page: 9
    steps:
      - move_s: 1.0
        joints_deg: &walk_ready_pose
          r_shoulder_pitch: 0
          l_shoulder_pitch: 0
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: -30
          l_elbow: -30
          r_hip_yaw: 0
          l_hip_yaw: 0
          r_hip_roll: -0.86
          l_hip_roll: 0.86
          r_hip_pitch: -36.15
          l_hip_pitch: -36.15
          r_knee: 53.19
          l_knee: 53.19
          r_ankle_pitch: -30.04
          l_ankle_pitch: -30.04
          r_ankle_roll: 0.86
          l_ankle_roll: -0.86
          head_pan: 0
          head_tilt: 0

  # Sit down into a deep squat: feet flat (hip + knee + ankle = 0 keeps the trunk upright),
  # hips ~120 mm above the floor and slightly behind the ankles, hands held forward over the
  # knees to keep the COM above the feet (Robotis page 15).
  sit:
    robotis_page: 15
    steps:
      - move_s: 0.8
        joints_deg: &half_squat
          r_hip_pitch: -40
          l_hip_pitch: -40
          r_knee: 75
          l_knee: 75
          r_ankle_pitch: -35
          l_ankle_pitch: -35
          r_shoulder_pitch: -10
          l_shoulder_pitch: -10
      - move_s: 0.8
        joints_deg: &squat_pose
          r_shoulder_pitch: -30
          l_shoulder_pitch: -30
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: -60
          l_elbow: -60
          r_hip_yaw: 0
          l_hip_yaw: 0
          r_hip_roll: 0
          l_hip_roll: 0
          r_hip_pitch: -65
          l_hip_pitch: -65
          r_knee: 125
          l_knee: 125
          r_ankle_pitch: -60
          l_ankle_pitch: -60
          r_ankle_roll: 0
          l_ankle_roll: 0
          head_pan: 0
          head_tilt: 0

  # Stand up from the squat through the half squat to walk_ready (Robotis page 16).
  stand:
    robotis_page: 16
    steps:
      - move_s: 0.8
        joints_deg: *half_squat
      - move_s: 0.8
        joints_deg: *walk_ready_pose

  # Forward get-up from lying face down (Robotis page 10). Pushing up with the arms swung
  # down under the chest from beside the body presses the hands into the floor near the hips
  # and tips the robot over its head, so the arms go out sideways along the floor first
  # (shoulder roll 75 deg), turn to point down (shoulder pitch -90, which only spins them
  # about their own axis), then swing in under the shoulders (roll back to 10): the hands press
  # beside the chest and lift it into a plank on hands and toes. Then the hips rise (pike, the
  # feet roll flat) and the knees bend into the crawl pose; crawl_to_squat, squat_push and
  # stand bring it up from hands and feet as after a crawl.
  get_up_prone:
    robotis_page: 10
    next: crawl_to_squat
    steps:
      - move_s: 0.4  # arms out sideways along the floor, face up off the floor
        joints_deg: {r_shoulder_roll: -75, l_shoulder_roll: 75, head_tilt: -25}
      - move_s: 0.4  # arms turn to point down (about their own axis)
        joints_deg: {r_shoulder_pitch: -90, l_shoulder_pitch: -90}
      - move_s: 0.8  # arms swing in under the shoulders: push-up into a plank on the toes
        joints_deg: {r_shoulder_roll: -10, l_shoulder_roll: 10}
      - move_s: 0.8  # pike: hips up, the feet roll flat
        pause_s: 0.5
        joints_deg:
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_ankle_pitch: -40
          l_ankle_pitch: -40
          r_shoulder_pitch: -110
          l_shoulder_pitch: -110
      - move_s: 0.8  # knees bend into the crawl pose on hands and feet
        pause_s: 0.5
        joints_deg: &crawl_pose
          r_shoulder_pitch: -90
          l_shoulder_pitch: -90
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: 0
          l_elbow: 0
          r_hip_yaw: 0
          l_hip_yaw: 0
          r_hip_roll: 0
          l_hip_roll: 0
          r_hip_pitch: -90
          l_hip_pitch: -90
          r_knee: 30
          l_knee: 30
          r_ankle_pitch: -30
          l_ankle_pitch: -30
          r_ankle_roll: 0
          l_ankle_roll: 0
          head_pan: 0
          head_tilt: 0

  # Backward get-up from lying on the back (Robotis page 11): a backward roll over the shoulder
  # onto the front, then get up as from lying face down (get_up_prone). Rolling sideways onto
  # the front reaches lying on the side but falls back, and sitting up cannot get the feet
  # under the seat within the hip flexion limit (-100 deg: with the knees drawn up the trunk
  # stays behind vertical). The arms press into the floor beside the hips, which pins the
  # shoulders while the hips flex fully, so the legs (lighter than the trunk) swing up and over
  # onto the shoulders (with the arms overhead instead, the same hip flexion sits the trunk up);
  # the knees tuck and the arms sweep on (shoulders to 150 deg) against the floor, which rolls
  # the body over the head onto the knees, face down; then it lies down straight. The sweep
  # was picked from a small hand grid (110 deg stays on the shoulders; 150 and 180 roll over);
  # conf/tuning/get_up_supine.yaml is the CEM search over the roll.
  get_up_supine:
    robotis_page: 11
    next: get_up_prone
    steps:
      - move_s: 0.4  # arms press down, hips flex: the legs swing up onto the shoulders
        joints_deg: {r_shoulder_pitch: 70, l_shoulder_pitch: 70, r_shoulder_roll: -15, l_shoulder_roll: 15, r_elbow: 0, l_elbow: 0, r_hip_pitch: -100, l_hip_pitch: -100, head_tilt: 25}
      - move_s: 0.3  # tuck, the arms sweep on: over the head onto the knees, face down
        pause_s: 0.6
        joints_deg: {r_knee: 130, l_knee: 130, r_ankle_pitch: 30, l_ankle_pitch: 30, r_shoulder_pitch: 150, l_shoulder_pitch: 150}
      - move_s: 0.8  # lie face down, straight, arms along the body
        pause_s: 0.5
        joints_deg: &lying_straight
          r_shoulder_pitch: 0
          l_shoulder_pitch: 0
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: 0
          l_hip_pitch: 0
          r_hip_roll: 0
          l_hip_roll: 0
          r_knee: 0
          l_knee: 0
          r_ankle_pitch: 0
          l_ankle_pitch: 0
          head_pan: 0
          head_tilt: 0

  # --- Crawling on hands and feet (Table I: forward ~0.5, backward ~0.25 body lengths/cycle)
  # The arms (hand 0.205 m from the shoulder) cannot reach the floor while the COM is over
  # the feet, so the entry is a controlled tip-over: a forward-leaning squat (COM ~43 mm ahead
  # of the ankles, hands ~40 mm above the floor), then full ankle dorsiflexion tips the trunk
  # onto straight arms (hands ~140 mm ahead of the ankles), then the legs straighten into the
  # crawl pose: a "bear crawl" on straight arms and flat feet, trunk about horizontal
  # (hip -90 puts the thighs under the hips; knee + ankle = 0 keeps the soles flat). On hands
  # and feet the limbs are twice as long as on hands and knees, so each stance sweeps further.
  to_crawl:
    next: forward_crawl
    steps: &to_crawl_steps
      - move_s: 0.8  # forward-leaning squat, arms forward
        joints_deg: &leaning_squat
          r_shoulder_pitch: -60
          l_shoulder_pitch: -60
          r_elbow: -20
          l_elbow: -20
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 120
          l_knee: 120
          r_ankle_pitch: -56
          l_ankle_pitch: -56
      - move_s: 0.6  # tip forward onto straight arms: hands and feet on the floor
        joints_deg: &hands_and_feet
          r_shoulder_pitch: -60
          l_shoulder_pitch: -60
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 120
          l_knee: 120
          r_ankle_pitch: -72
          l_ankle_pitch: -72
      - move_s: 0.6  # legs straighten: the hips rise to shoulder height (crawl pose)
        joints_deg: *crawl_pose

  # The entry of to_crawl, then a slow settle from the crawl pose (COM 0.162 m) down to the
  # backward trot's height (0.133 m in steady state): without it the first cycle dropped the
  # body 30 mm onto a hand (10.3 BW, the page's only tick over 6 BW) and a foot. The settle
  # pose is the trot's mean measured joint angles over cycles 3-6 (shoulders -113, elbows
  # about -16 with the hands planted at -8, hips -54, ankles -38) with the knees at 45 instead
  # of 54: picked from four poses (this, 54 deg knees, the trot's cycle-start pose, the mean
  # of its keyframes) on the nominal world and the acceptance set (issue 15; docs/paper2.md).
  to_back_crawl:
    next: backward_crawl
    steps:
      - move_s: 0.8
        joints_deg: *leaning_squat
      - move_s: 0.6
        joints_deg: *hands_and_feet
      - move_s: 0.6
        joints_deg: *crawl_pose
      - move_s: 0.6
        pause_s: 0.2
        joints_deg:
          r_shoulder_pitch: -113.1
          l_shoulder_pitch: -113.1
          r_elbow: -8.0
          l_elbow: -8.0
          r_hip_pitch: -54.3
          l_hip_pitch: -54.3
          r_knee: 45.0
          l_knee: 45.0
          r_ankle_pitch: -38.3
          l_ankle_pitch: -38.3

  # One crawl cycle = a diagonal trot: the left hand and right foot swing forward (lifted by
  # bending the elbow / the knee) while the right hand and left foot push back, plant; mirror.
  # Steps 2-3 mirror steps 0-1. Keyframes tuned by conf/tuning/forward_crawl.yaml (robust:
  # nominal + the acceptance worlds, with penalties for force spikes, airborne ticks and
  # chattering hands; issue 15, judged held out in docs/paper2.md).
  forward_crawl:
    repeat: 6
    next: from_crawl
    exit: from_crawl
    steps:
    - move_s: 0.227
      joints_deg:
        l_shoulder_pitch: -84.2
        l_elbow: -67.2
        r_shoulder_pitch: -78.7
        r_elbow: 0.0
        r_hip_pitch: -96.4
        r_knee: 102.6
        r_ankle_pitch: -66.3
        l_hip_pitch: -58.6
        l_knee: 41.8
        l_ankle_pitch: -25.5
    - move_s: 0.14
      joints_deg:
        l_elbow: -4.5
        r_knee: 58.3
        r_ankle_pitch: -72.0
    - move_s: 0.227
      joints_deg:
        r_shoulder_pitch: -84.2
        r_elbow: -67.2
        l_shoulder_pitch: -78.7
        l_elbow: 0.0
        l_hip_pitch: -96.4
        l_knee: 102.6
        l_ankle_pitch: -66.3
        r_hip_pitch: -58.6
        r_knee: 41.8
        r_ankle_pitch: -25.5
    - move_s: 0.14
      joints_deg:
        r_elbow: -4.5
        l_knee: 58.3
        l_ankle_pitch: -72.0

  # --- The 4-beat forward crawl (issue 15, session 8; judged in docs/paper2.md)
  # to_crawl's entry, then a settle into the last keyframe of forward_walk (the right hand
  # lifted, three limbs down), so the walk's first step is one of its own steps: from the crawl
  # pose the first step dropped the body onto the limbs (airborne ticks in cycle 1). The
  # settle pose is that of the first draft (the search tunes forward_walk only).
  to_crawl_walk:
    next: forward_walk
    steps:
    - move_s: 0.8
      joints_deg: *leaning_squat
    - move_s: 0.6
      joints_deg: *hands_and_feet
    - move_s: 0.6
      joints_deg: *crawl_pose
    - move_s: 0.6
      pause_s: 0.2
      joints_deg: {l_elbow: 0.0, r_elbow: -30.0, l_shoulder_pitch: -102.0, r_shoulder_pitch: -105.0, l_hip_pitch: -56.3, r_hip_pitch: -83.7, l_knee: 18.9, r_knee: 54.6, l_ankle_pitch: -58.2, r_ankle_pitch: -66.5, l_shoulder_roll: 20.0, r_shoulder_roll: -20.0, l_ankle_roll: 0.0, r_ankle_roll: 0.0}

  # A lateral-sequence walk on hands and feet: the left foot, left hand, right foot, right
  # hand swing in turn, each lifted (knee or elbow bent) at one keyframe while the three others
  # push back; 7 keyframes because a page holds 7 steps, so the right hand plants on step 0
  # while the left foot lifts (the one step with two limbs, a diagonal pair, in the air).
  # Keyframes tuned by conf/tuning/forward_walk.yaml (its header: the phases, the legs' stance
  # profile, the sway); tests/tuning/test_forward_walk_page.py checks the footfall order.
  forward_walk:
    repeat: 6
    next: from_crawl
    exit: from_crawl
    steps:
    - move_s: 0.226
      joints_deg:
        l_elbow: 0.0
        r_elbow: 0.0
        l_shoulder_pitch: -111.7
        r_shoulder_pitch: -148.9
        l_hip_pitch: -76.2
        r_hip_pitch: -79.5
        l_knee: 61.8
        r_knee: 46.8
        l_ankle_pitch: -70.0
        r_ankle_pitch: -70.5
        l_shoulder_roll: 30.4
        r_shoulder_roll: -26.2
        l_ankle_roll: -11.7
        r_ankle_roll: -11.7
    - move_s: 0.276
      joints_deg:
        l_elbow: 0.0
        r_elbow: 0.0
        l_shoulder_pitch: -102.4
        r_shoulder_pitch: -139.6
        l_hip_pitch: -91.7
        r_hip_pitch: -72.7
        l_knee: 59.2
        r_knee: 38.8
        l_ankle_pitch: -70.7
        r_ankle_pitch: -69.2
        l_shoulder_roll: 27.4
        r_shoulder_roll: -29.2
        l_ankle_roll: -13.4
        r_ankle_roll: -13.4
    - move_s: 0.272
      joints_deg:
        l_elbow: -64.8
        r_elbow: 0.0
        l_shoulder_pitch: -125.6
        r_shoulder_pitch: -130.3
        l_hip_pitch: -85.7
        r_hip_pitch: -65.2
        l_knee: 53.5
        r_knee: 28.7
        l_ankle_pitch: -71.0
        r_ankle_pitch: -66.7
        l_shoulder_roll: 25.1
        r_shoulder_roll: -31.6
        l_ankle_roll: -5.1
        r_ankle_roll: -5.1
    - move_s: 0.276
      joints_deg:
        l_elbow: 0.0
        r_elbow: 0.0
        l_shoulder_pitch: -148.9
        r_shoulder_pitch: -121.0
        l_hip_pitch: -79.5
        r_hip_pitch: -55.7
        l_knee: 46.8
        r_knee: 14.4
        l_ankle_pitch: -70.5
        r_ankle_pitch: -61.9
        l_shoulder_roll: 25.2
        r_shoulder_roll: -31.5
        l_ankle_roll: 7.1
        r_ankle_roll: 7.1
    - move_s: 0.272
      joints_deg:
        l_elbow: 0.0
        r_elbow: 0.0
        l_shoulder_pitch: -139.6
        r_shoulder_pitch: -111.7
        l_hip_pitch: -72.7
        r_hip_pitch: -76.2
        l_knee: 38.8
        r_knee: 61.8
        l_ankle_pitch: -69.2
        r_ankle_pitch: -70.0
        l_shoulder_roll: 27.7
        r_shoulder_roll: -29.0
        l_ankle_roll: 13.9
        r_ankle_roll: 13.9
    - move_s: 0.276
      joints_deg:
        l_elbow: 0.0
        r_elbow: 0.0
        l_shoulder_pitch: -130.3
        r_shoulder_pitch: -102.4
        l_hip_pitch: -65.2
        r_hip_pitch: -91.7
        l_knee: 28.7
        r_knee: 59.2
        l_ankle_pitch: -66.7
        r_ankle_pitch: -70.7
        l_shoulder_roll: 30.6
        r_shoulder_roll: -26.0
        l_ankle_roll: 10.2
        r_ankle_roll: 10.2
    - move_s: 0.272
      joints_deg:
        l_elbow: 0.0
        r_elbow: -64.8
        l_shoulder_pitch: -121.0
        r_shoulder_pitch: -125.6
        l_hip_pitch: -55.7
        r_hip_pitch: -85.7
        l_knee: 14.4
        r_knee: 53.5
        l_ankle_pitch: -61.9
        r_ankle_pitch: -71.0
        l_shoulder_roll: 31.9
        r_shoulder_roll: -24.8
        l_ankle_roll: -1.1
        r_ankle_roll: -1.1

  # The forward cycle reversed: the lifted limbs swing back while the planted ones push the
  # body backwards. Keyframes tuned by conf/tuning/backward_crawl.yaml, then
  # conf/tuning/backward_crawl_refine.yaml (robust, with physical penalties; issue 15, judged
  # held out in docs/paper2.md). Session 9: the push (steps 0, 2) takes 0.25 s and the plant
  # (steps 1, 3) 0.7 s, was 0.171 and 0.237: in 0.237 s the knee extended at the servo's speed
  # limit and slammed the foot down (7.5 BW between the stored ticks); picked on the tuning
  # config's objective over every physics step, nominal + acceptance worlds.
  backward_crawl:
    repeat: 6
    next: from_crawl
    exit: from_crawl
    steps:
    - move_s: 0.25
      joints_deg:
        l_shoulder_pitch: -100.0
        l_elbow: -56.8
        r_shoulder_pitch: -125.7
        r_elbow: 0.0
        r_hip_pitch: -48.4
        r_knee: 105.6
        r_ankle_pitch: -13.1
        l_hip_pitch: -86.5
        l_knee: 42.0
        l_ankle_pitch: -63.2
    - move_s: 0.7
      joints_deg:
        l_elbow: -8.3
        r_knee: 26.5
        r_ankle_pitch: -13.2
    - move_s: 0.25
      joints_deg:
        r_shoulder_pitch: -100.0
        r_elbow: -56.8
        l_shoulder_pitch: -125.7
        l_elbow: 0.0
        l_hip_pitch: -48.4
        l_knee: 105.6
        l_ankle_pitch: -13.1
        r_hip_pitch: -86.5
        r_knee: 42.0
        r_ankle_pitch: -63.2
    - move_s: 0.7
      joints_deg:
        r_elbow: -8.3
        l_knee: 26.5
        l_ankle_pitch: -13.2

  # The end of a crawl: settle in the crawl pose on hands and feet, then back up to standing
  # (crawl_to_squat -> squat_push -> stand).
  from_crawl:
    next: crawl_to_squat
    steps:
      - move_s: 0.6
        pause_s: 0.4
        joints_deg: *crawl_pose

  # From hands and feet down into the deepest squat the limits allow (hips -100, knees 130,
  # ankles -72: the hands just reach the floor ~85 mm ahead of the ankles), then walk the hands
  # back one at a time (lift by bending the elbow, swing back, plant). The COM is still ~60 mm
  # ahead of the ankles, beyond the toes (52 mm): no sequence of poses with the hands on the
  # floor has it over the feet (a kinematic search over hips, knees, ankles, shoulders and
  # elbows found none), so squat_push has to throw it back.
  crawl_to_squat:
    next: squat_push
    steps:
      - move_s: 0.6
        pause_s: 0.3
        joints_deg: &deep_hands_and_feet
          r_shoulder_pitch: -55
          l_shoulder_pitch: -55
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 130
          l_knee: 130
          r_ankle_pitch: -72
          l_ankle_pitch: -72
          head_tilt: 0
      - move_s: 0.15  # right hand up ...
        joints_deg: {r_elbow: -50}
      - move_s: 0.2  # ... back ...
        joints_deg: {r_shoulder_pitch: -35}
      - move_s: 0.2  # ... and down
        pause_s: 0.2
        joints_deg: {r_elbow: 0}
      - move_s: 0.15  # the left hand likewise
        joints_deg: {l_elbow: -50}
      - move_s: 0.2
        joints_deg: {l_shoulder_pitch: -35}
      - move_s: 0.2
        pause_s: 0.3
        joints_deg: {l_elbow: 0}

  # The throw back onto the feet: the shoulders flex hard against the planted hands (-150 deg
  # in 0.25 s) while the ankles plantarflex, which lifts the body off its feet for a moment and
  # sets it down ~30 mm further back with the COM over the feet; then the hands come off the
  # floor and the hips rise slowly into the squat (stand follows). The landing is sensitive to
  # the state the throw starts from: these values were picked by a small grid search from the
  # states the forward crawl, the backward crawl and the prone get-up reach crawl_to_squat in
  # (all three stand up); conf/tuning/squat_push.yaml is the CEM search over the same runs.
  squat_push:
    next: stand
    steps:
      - move_s: 0.25
        joints_deg: {r_shoulder_pitch: -150, l_shoulder_pitch: -150, r_ankle_pitch: -56, l_ankle_pitch: -56, r_hip_pitch: -100, l_hip_pitch: -100, head_tilt: 20}
      - move_s: 0.3
        joints_deg: {r_shoulder_pitch: -20, l_shoulder_pitch: -20, r_elbow: -20, l_elbow: -20}
      - move_s: 1.2
        pause_s: 0.3
        joints_deg: {r_shoulder_pitch: -30, l_shoulder_pitch: -30, r_elbow: -60, l_elbow: -60, r_hip_pitch: -65, l_hip_pitch: -65, r_knee: 125, l_knee: 125, r_ankle_pitch: -60, l_ankle_pitch: -60, head_tilt: 0}

  # --- Handstand (Table I: ~0.1 body lengths, small adjustments only)
  # Standing -> leaning squat -> hands on the floor (as to_crawl) -> pike: elbows bend, the
  # head tilts down and the hips rise -> the legs lift towards the trunk. Steps 2-3 were tuned
  # by conf/tuning/handstand.yaml when the hands were 15 mm spheres (the robot then rolled on
  # into a tripod on head and hands); on the forearm-end hands (conf/robot/darwin_op.yaml) it
  # ends in a pike on flat hands and the feet, nearly all the weight on the hands, from which
  # handstand_up presses up.
  to_handstand:
    next: handstand_up
    steps:
    - move_s: 0.8
      joints_deg:
        r_shoulder_pitch: -60.0
        l_shoulder_pitch: -60.0
        r_elbow: -20.0
        l_elbow: -20.0
        r_hip_pitch: -100.0
        l_hip_pitch: -100.0
        r_knee: 120.0
        l_knee: 120.0
        r_ankle_pitch: -56.0
        l_ankle_pitch: -56.0
    - move_s: 0.6
      joints_deg:
        r_shoulder_pitch: -60.0
        l_shoulder_pitch: -60.0
        r_elbow: 0.0
        l_elbow: 0.0
        r_hip_pitch: -100.0
        l_hip_pitch: -100.0
        r_knee: 120.0
        l_knee: 120.0
        r_ankle_pitch: -72.0
        l_ankle_pitch: -72.0
    - move_s: 1.2
      joints_deg:
        r_shoulder_pitch: -60.0
        l_shoulder_pitch: -60.0
        r_elbow: -46.9
        l_elbow: -46.9
        head_tilt: -8.0
        r_hip_pitch: -89.8
        l_hip_pitch: -89.8
        r_knee: 77.8
        l_knee: 77.8
        r_ankle_pitch: 26.5
        l_ankle_pitch: 26.5
    - move_s: 0.919
      pause_s: 0.2
      joints_deg:
        r_shoulder_pitch: -60.0
        l_shoulder_pitch: -60.0
        r_elbow: -62.1
        l_elbow: -62.1
        head_tilt: -25
        r_hip_pitch: -100.0
        l_hip_pitch: -100.0
        r_knee: 0.0
        l_knee: 0.0
        r_ankle_pitch: 29.9
        l_ankle_pitch: 29.9

  # The press from the pike on hands and feet to a straight handstand, with the active balance
  # on the hands (balance: hands, locomo.motions.hand_balance: the shoulders keep the COM over
  # the hands' faces from the IMU). Each keyframe is a pose with the forearms vertical and the
  # COM straight above the hands (the press family of docs/scripts/handstand_balance.py): the
  # elbows straighten from -60 deg as the shoulders open and the hips lift the legs over the
  # trunk; open loop the same keyframes push the body back onto its feet.
  handstand_up:
    balance: hands
    next: handstand
    steps:
      - move_s: 1.5
        joints_deg: {r_shoulder_pitch: -92, l_shoulder_pitch: -92, r_elbow: -60, l_elbow: -60, r_hip_pitch: -100, l_hip_pitch: -100, r_knee: 0, l_knee: 0, r_ankle_pitch: 0, l_ankle_pitch: 0}
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -124, l_shoulder_pitch: -124, r_elbow: -45, l_elbow: -45, r_hip_pitch: -70, l_hip_pitch: -70}
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -141, l_shoulder_pitch: -141, r_elbow: -30, l_elbow: -30, r_hip_pitch: -40, l_hip_pitch: -40}
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -154, l_shoulder_pitch: -154, r_elbow: -15, l_elbow: -15, r_hip_pitch: -10, l_hip_pitch: -10}
      - move_s: 1.0
        pause_s: 0.5
        joints_deg: {r_shoulder_pitch: -167, l_shoulder_pitch: -167, r_elbow: 0, l_elbow: 0, r_hip_pitch: 20, l_hip_pitch: 20}

  # One handstand cycle, balanced on the hands: the legs sway a little over the trunk (hips
  # +-3 deg: the paper's "small positional adjustments") while the balance keeps the COM over
  # the hands.
  handstand:
    balance: hands
    repeat: 5
    next: handstand_down
    exit: handstand_down
    steps:
      - move_s: 0.3
        pause_s: 0.2
        joints_deg: {r_hip_pitch: 23, l_hip_pitch: 23}
      - move_s: 0.3
        pause_s: 0.2
        joints_deg: {r_hip_pitch: 17, l_hip_pitch: 17}

  # The press backwards, balanced: from the straight handstand down through the same poses to
  # the pike, until the feet are back on the floor behind the hands.
  handstand_down:
    balance: hands
    next: from_handstand
    steps:
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -154, l_shoulder_pitch: -154, r_elbow: -15, l_elbow: -15, r_hip_pitch: -10, l_hip_pitch: -10}
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -141, l_shoulder_pitch: -141, r_elbow: -30, l_elbow: -30, r_hip_pitch: -40, l_hip_pitch: -40}
      - move_s: 1.0
        joints_deg: {r_shoulder_pitch: -124, l_shoulder_pitch: -124, r_elbow: -45, l_elbow: -45, r_hip_pitch: -70, l_hip_pitch: -70}
      - move_s: 1.5
        joints_deg: {r_shoulder_pitch: -92, l_shoulder_pitch: -92, r_elbow: -60, l_elbow: -60, r_hip_pitch: -100, l_hip_pitch: -100}

  # The way back from the pike (written for the tripod of the sphere hands; on the forearm-end
  # hands it starts from handstand_down's pike on hands and feet): the knees tuck to the chest,
  # then the elbows straighten and the arms swing back towards the hips, and the body tips back
  # onto its feet behind the hands, low, with the trunk still head down. From there
  # crawl_to_squat's throw tips it over the head, so it lies down straight, face down, and gets
  # up as from lying prone (get_up_prone -> ... -> stand). Hand-made;
  # conf/tuning/from_handstand.yaml is the CEM search over the tuck and the push.
  from_handstand:
    next: get_up_prone
    steps:
      - move_s: 0.6  # tuck: knees to the chest
        pause_s: 0.3
        joints_deg: {r_knee: 130, l_knee: 130, r_ankle_pitch: 0, l_ankle_pitch: 0}
      - move_s: 0.4  # elbows straighten, arms back: the head lifts, the feet come down
        pause_s: 0.3
        joints_deg: {r_elbow: 0, l_elbow: 0, r_shoulder_pitch: 0, l_shoulder_pitch: 0, head_tilt: 0}
      - move_s: 0.8  # lie face down, straight, arms along the body
        pause_s: 0.5
        joints_deg: *lying_straight

  # --- Hopping (Table I: in place, no displacement)
  # From walk_ready: crouch with the arms back, extend the legs in one 31 ms command (the
  # servos then run at their speed limit) while the arms swing forward, then tuck the legs
  # hard (knees to 122 deg): the extension gives the body a little upward speed and the tuck
  # pulls the feet off the floor faster than the body falls, so the robot is airborne for
  # ~0.1 s each cycle; land in the walk_ready crouch. Tuned by conf/tuning/in_place_hop.yaml.
  in_place_hop:
    repeat: 3
    exit: walk_ready
    steps:
    - move_s: 0.232
      joints_deg:
        r_shoulder_pitch: 25.4
        l_shoulder_pitch: 25.4
        r_hip_pitch: -66.1
        l_hip_pitch: -66.1
        r_knee: 85.3
        l_knee: 85.3
        r_ankle_pitch: -43.7
        l_ankle_pitch: -43.7
    - move_s: 0.031
      joints_deg:
        r_shoulder_pitch: -46.7
        l_shoulder_pitch: -46.7
        r_hip_pitch: 6.7
        l_hip_pitch: 6.7
        r_knee: 27.3
        l_knee: 27.3
        r_ankle_pitch: 4.9
        l_ankle_pitch: 4.9
    - move_s: 0.043
      joints_deg:
        r_shoulder_pitch: 0.0
        l_shoulder_pitch: 0.0
        r_hip_pitch: -40.2
        l_hip_pitch: -40.2
        r_knee: 122.2
        l_knee: 122.2
        r_ankle_pitch: -72
        l_ankle_pitch: -72
    - move_s: 0.229
      pause_s: 0.08
      joints_deg: *walk_ready_pose

  # Like in_place_hop, but crouched with the hips flexed further (trunk leaning forward) so
  # the extension pushes forward as well as up; the tuck swings the feet forward under the
  # body for the landing. Tuned by conf/tuning/forward_hop.yaml (from the in-place hop).
  forward_hop:
    repeat: 6
    exit: walk_ready
    steps:
    - move_s: 0.2
      joints_deg:
        r_shoulder_pitch: 13.8
        l_shoulder_pitch: 13.8
        r_hip_pitch: -70.7
        l_hip_pitch: -70.7
        r_knee: 63.3
        l_knee: 63.3
        r_ankle_pitch: -36.3
        l_ankle_pitch: -36.3
    - move_s: 0.037
      joints_deg:
        r_shoulder_pitch: -68.4
        l_shoulder_pitch: -68.4
        r_hip_pitch: -2.8
        l_hip_pitch: -2.8
        r_knee: 61.2
        l_knee: 61.2
        r_ankle_pitch: -0.1
        l_ankle_pitch: -0.1
    - move_s: 0.053
      joints_deg:
        r_shoulder_pitch: 0.0
        l_shoulder_pitch: 0.0
        r_hip_pitch: -70.9
        l_hip_pitch: -70.9
        r_knee: 123.3
        l_knee: 123.3
        r_ankle_pitch: -64.1
        l_ankle_pitch: -64.1
    - move_s: 0.215
      pause_s: 0.09
      joints_deg: *walk_ready_pose

  # --- The pitched walking trot (issue 15, session 9; docs/paper2.md, forward crawl).
  # Written by python docs/scripts/pitched_trot_pages.py pitch_deg=15.22 hip_height_mm=154.9 stride_mm=114 foot_centre_mm=-103 hand_centre_mm=0 foot_lift_mm=14.48 hand_lift_mm=20 swing_s=0.2798 plant_s=0.2 overlap_s=0.18 arm_spread_deg=8.074 settle_s=0.8 roll_back_deg=19 hand_press_mm=0 foot_press_mm=0 leg_extra_mm=0 arm_extra_mm=0 keyframes_per_half=2 back_press_mm=0
  # to_crawl's entry, then a slow settle into the trot's last keyframe (nose up).
  to_pitch_trot:
    next: pitched_trot
    steps:
    - move_s: 0.8
      joints_deg: *leaning_squat
    - move_s: 0.6
      joints_deg: *hands_and_feet
    - move_s: 0.6
      joints_deg: *crawl_pose
    - move_s: 0.800
      pause_s: 0.2
      joints_deg: {l_ankle_pitch: -66.5, l_elbow: -31.9, l_hip_pitch: -99.8, l_knee: 91.5, l_shoulder_pitch: -37.2, l_shoulder_roll: 8.1, r_ankle_pitch: -48.8, r_elbow: -31.9, r_hip_pitch: -34.5, r_knee: 27.5, r_shoulder_pitch: -73.9, r_shoulder_roll: -8.1}

  # A diagonal trot with the trunk pitched nose up (a longer foot sweep under the hip):
  # the left hand and right foot swing while the others push, a pause with all four at
  # floor height (simulated they are not all down: docs/paper2.md), the mirror.
  pitched_trot:
    repeat: 6
    next: from_crawl
    exit: from_crawl
    steps:
    - move_s: 0.280
      joints_deg: {l_ankle_pitch: -71.4, l_elbow: -73.9, l_hip_pitch: -65.6, l_knee: 62.3, l_shoulder_pitch: -29.2, l_shoulder_roll: 8.1, r_ankle_pitch: -72.0, r_elbow: -48.9, r_hip_pitch: -67.9, r_knee: 74.1, r_shoulder_pitch: -45.2, r_shoulder_roll: -8.1}
    - move_s: 0.200
      pause_s: 0.180
      joints_deg: {l_ankle_pitch: -48.8, l_elbow: -31.9, l_hip_pitch: -34.5, l_knee: 27.5, l_shoulder_pitch: -73.9, l_shoulder_roll: 8.1, r_ankle_pitch: -66.5, r_elbow: -31.9, r_hip_pitch: -99.8, r_knee: 91.5, r_shoulder_pitch: -37.2, r_shoulder_roll: -8.1}
    - move_s: 0.280
      joints_deg: {l_ankle_pitch: -72.0, l_elbow: -48.9, l_hip_pitch: -67.9, l_knee: 74.1, l_shoulder_pitch: -45.2, l_shoulder_roll: 8.1, r_ankle_pitch: -71.4, r_elbow: -73.9, r_hip_pitch: -65.6, r_knee: 62.3, r_shoulder_pitch: -29.2, r_shoulder_roll: -8.1}
    - move_s: 0.200
      pause_s: 0.180
      joints_deg: {l_ankle_pitch: -66.5, l_elbow: -31.9, l_hip_pitch: -99.8, l_knee: 91.5, l_shoulder_pitch: -37.2, l_shoulder_roll: 8.1, r_ankle_pitch: -48.8, r_elbow: -31.9, r_hip_pitch: -34.5, r_knee: 27.5, r_shoulder_pitch: -73.9, r_shoulder_roll: -8.1}
