# DARwIn-OP motion pages (paper 2: motion manager, Algorithm 1; locomo.motions.pages).
# Joint angles in degrees in the project convention (pitch about +y: hip flexion < 0, knee
# flexion > 0, ankle dorsiflexion < 0, shoulder pitch < 0 = arm forward/up, elbow < 0 = flexed;
# roll about +x: right-arm/right-leg abduction < 0, left > 0). Zero = standing straight, arms
# hanging down. A step lists only the joints it moves; the others keep their targets.
# move_s: time to reach the step's targets (linear interpolation), pause_s: hold afterwards.
# robotis_page: the slot in motion_4096.bin (Robotis standard numbers where one exists).
# These keyframes are a physically reasoned first draft; a later stage tunes them in pybullet.
# First pybullet check (flat floor): init, walk_ready, sit, stand hold; to_crawl reaches hands
# and knees and the crawl cycles move ~0.05 m (forward) / ~0.06 m (backward) per cycle;
# from_crawl, the get-ups, the handstand and the hops still end on the floor.
# Alternative locomotion modes (paper 2, Table I) start at the entry page named under `modes`
# and run to the end of their next-chain; each ends standing in walk_ready.

modes:
  forward_crawl: to_crawl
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

  # Forward get-up from lying face down (Robotis page 10): hands under the chest, push the
  # chest up with straight arms while tucking the knees under the hips, rotate the arms
  # towards the feet so the trunk tips back over the feet, then squat and stand.
  get_up_prone:
    robotis_page: 10
    steps:
      - move_s: 0.5  # hands under the shoulders, legs straight
        joints_deg:
          r_shoulder_pitch: -90
          l_shoulder_pitch: -90
          r_shoulder_roll: -20
          l_shoulder_roll: 20
          r_elbow: -70
          l_elbow: -70
          r_hip_pitch: 0
          l_hip_pitch: 0
          r_knee: 0
          l_knee: 0
          r_ankle_pitch: 0
          l_ankle_pitch: 0
      - move_s: 0.6  # push up: straighten the elbows, start pulling the knees in
        joints_deg:
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: -60
          l_hip_pitch: -60
          r_knee: 90
          l_knee: 90
      - move_s: 0.6  # knees under the hips, feet flat behind; arms swing towards the feet
        joints_deg:
          r_shoulder_pitch: -60
          l_shoulder_pitch: -60
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 125
          l_knee: 125
          r_ankle_pitch: -40
          l_ankle_pitch: -40
      - move_s: 0.6  # arms push the trunk up and back over the feet
        joints_deg:
          r_shoulder_pitch: -10
          l_shoulder_pitch: -10
          r_hip_pitch: -85
          l_hip_pitch: -85
          r_ankle_pitch: -50
          l_ankle_pitch: -50
      - move_s: 0.8  # settle in the squat
        joints_deg: *squat_pose
      - move_s: 0.8
        joints_deg: *half_squat
      - move_s: 0.8
        joints_deg: *walk_ready_pose

  # Backward get-up from lying on the back (Robotis page 11): arms behind push the trunk up
  # into sitting, the feet are pulled under the seat, the arms push the hips forward over the
  # feet, then squat and stand.
  get_up_supine:
    robotis_page: 11
    steps:
      - move_s: 0.5  # arms down beside the body reach behind, knees up
        joints_deg:
          r_shoulder_pitch: 45
          l_shoulder_pitch: 45
          r_shoulder_roll: -15
          l_shoulder_roll: 15
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: -45
          l_hip_pitch: -45
          r_knee: 60
          l_knee: 60
      - move_s: 0.5  # arms press the floor behind: the trunk rises to sitting
        joints_deg:
          r_shoulder_pitch: 110
          l_shoulder_pitch: 110
          r_hip_pitch: -90
          l_hip_pitch: -90
          r_knee: 30
          l_knee: 30
      - move_s: 0.5  # feet pulled under the seat
        joints_deg:
          r_shoulder_pitch: 120
          l_shoulder_pitch: 120
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 130
          l_knee: 130
          r_ankle_pitch: -60
          l_ankle_pitch: -60
      - move_s: 0.6  # arms push the hips forward over the feet; trunk leans forward
        joints_deg:
          r_shoulder_pitch: 150
          l_shoulder_pitch: 150
          r_ankle_pitch: -70
          l_ankle_pitch: -70
      - move_s: 0.6  # arms come forward to balance the squat
        joints_deg:
          r_shoulder_pitch: -30
          l_shoulder_pitch: -30
          r_hip_pitch: -75
          l_hip_pitch: -75
          r_knee: 125
          l_knee: 125
          r_ankle_pitch: -55
          l_ankle_pitch: -55
      - move_s: 0.8
        joints_deg: *squat_pose
      - move_s: 1.2  # stand up (through the half squat in one slower move)
        joints_deg: *walk_ready_pose

  # --- Crawling on hands and knees (Table I: forward ~0.5, backward ~0.25 body lengths/cycle)
  # The arms (hand 0.205 m from the shoulder) cannot reach the floor while the COM is over
  # the feet, so the entry is a controlled tip-over: a forward-leaning squat (COM ~43 mm ahead
  # of the ankles, hands ~40 mm above the floor), then full ankle dorsiflexion tips the trunk
  # onto straight arms (hands ~140 mm ahead of the ankles, COM between hands and feet), then
  # the knees come down. Crawl pose: trunk ~10 deg short of horizontal (head up), arms down
  # (shoulder pitch -90) with elbows bent 60, thighs down (hip -90), shanks rising behind the
  # knees (knee 115), feet plantar-flexed: hands and knees touch the floor, the feet do not.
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
      - move_s: 0.6  # knees down while the hands hold the trunk
        joints_deg:
          r_shoulder_pitch: -80
          l_shoulder_pitch: -80
          r_hip_pitch: -95
          l_hip_pitch: -95
          r_knee: 130
          l_knee: 130
          r_ankle_pitch: 0
          l_ankle_pitch: 0
      - move_s: 0.5  # crawl pose
        joints_deg: &crawl_pose
          r_shoulder_pitch: -90
          l_shoulder_pitch: -90
          r_shoulder_roll: -10
          l_shoulder_roll: 10
          r_elbow: -60
          l_elbow: -60
          r_hip_yaw: 0
          l_hip_yaw: 0
          r_hip_roll: -5
          l_hip_roll: 5
          r_hip_pitch: -90
          l_hip_pitch: -90
          r_knee: 115
          l_knee: 115
          r_ankle_pitch: 60
          l_ankle_pitch: 60
          r_ankle_roll: 0
          l_ankle_roll: 0
          head_pan: 0
          head_tilt: 0

  # Same entry as to_crawl, continuing into backward_crawl.
  to_back_crawl:
    next: backward_crawl
    steps: *to_crawl_steps

  # One crawl cycle = a diagonal trot: left hand + right knee swing forward (lifted by bending
  # the elbow / flexing the hip and knee more) while right hand + left knee push back, plant,
  # mirror.
  forward_crawl:
    repeat: 4
    next: from_crawl
    exit: from_crawl
    steps:
      - move_s: 0.3  # swing L hand + R knee forward, push with R hand + L knee
        joints_deg:
          l_shoulder_pitch: -115
          l_elbow: -85
          r_shoulder_pitch: -70
          r_elbow: -50
          r_hip_pitch: -100
          r_knee: 125
          l_hip_pitch: -70
          l_knee: 105
      - move_s: 0.15  # plant L hand and R knee
        joints_deg:
          l_elbow: -60
          r_knee: 115
      - move_s: 0.3  # mirror: swing R hand + L knee, push with L hand + R knee
        joints_deg:
          r_shoulder_pitch: -115
          r_elbow: -85
          l_shoulder_pitch: -70
          l_elbow: -50
          l_hip_pitch: -100
          l_knee: 125
          r_hip_pitch: -70
          r_knee: 105
      - move_s: 0.15  # plant R hand and L knee
        joints_deg:
          r_elbow: -60
          l_knee: 115

  # The forward cycle reversed: the lifted limbs swing back towards the feet while the planted
  # ones push the body backwards (the paper found too little reverse momentum).
  backward_crawl:
    repeat: 4
    next: from_crawl
    exit: from_crawl
    steps:
      - move_s: 0.3  # swing L hand + R knee back, push with R hand + L knee
        joints_deg:
          l_shoulder_pitch: -70
          l_elbow: -85
          r_shoulder_pitch: -115
          r_elbow: -60
          r_hip_pitch: -70
          r_knee: 125
          l_hip_pitch: -100
          l_knee: 115
      - move_s: 0.15  # plant L hand and R knee
        joints_deg:
          l_elbow: -50
          r_knee: 105
      - move_s: 0.3  # mirror
        joints_deg:
          r_shoulder_pitch: -70
          r_elbow: -85
          l_shoulder_pitch: -115
          l_elbow: -60
          l_hip_pitch: -70
          l_knee: 125
          r_hip_pitch: -100
          r_knee: 115
      - move_s: 0.15
        joints_deg:
          r_elbow: -50
          l_knee: 105

  # Back from hands and knees, the entry reversed: knees up onto the feet (hands and feet),
  # straight arms push the trunk back until the COM is over the feet, squat, stand.
  from_crawl:
    steps:
      - move_s: 0.5
        joints_deg: *crawl_pose
      - move_s: 0.6  # feet under the hips, knees lift
        joints_deg:
          r_shoulder_pitch: -80
          l_shoulder_pitch: -80
          r_elbow: 0
          l_elbow: 0
          r_hip_pitch: -95
          l_hip_pitch: -95
          r_knee: 130
          l_knee: 130
          r_ankle_pitch: 0
          l_ankle_pitch: 0
      - move_s: 0.6
        joints_deg: *hands_and_feet
      - move_s: 0.8  # arms push the trunk back over the feet
        joints_deg:
          r_shoulder_pitch: -20
          l_shoulder_pitch: -20
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 120
          l_knee: 120
          r_ankle_pitch: -56
          l_ankle_pitch: -56
      - move_s: 0.8
        joints_deg: *squat_pose
      - move_s: 0.8
        joints_deg: *half_squat
      - move_s: 0.8
        joints_deg: *walk_ready_pose

  # --- Handstand (Table I: ~0.1 body lengths, small adjustments only)
  # Standing -> forward-leaning squat -> tip onto the hands (as in to_crawl).
  to_handstand:
    next: handstand
    steps:
      - move_s: 0.8
        joints_deg: *leaning_squat
      - move_s: 0.6
        joints_deg: *hands_and_feet

  # Straighten the knees so the hips rise over the hands (pike), kick the legs up while the
  # arms rotate overhead (the trunk turns head-down), hold, shuffle the hands a little, then
  # fold back down into the pike.
  handstand:
    next: from_handstand
    exit: from_handstand
    steps:
      - move_s: 0.5  # pike: hips over the hands
        joints_deg:
          r_shoulder_pitch: -120
          l_shoulder_pitch: -120
          r_knee: 40
          l_knee: 40
          r_ankle_pitch: -20
          l_ankle_pitch: -20
      - move_s: 0.4  # kick up
        joints_deg:
          r_shoulder_pitch: -160
          l_shoulder_pitch: -160
          r_hip_pitch: -40
          l_hip_pitch: -40
          r_knee: 0
          l_knee: 0
          r_ankle_pitch: 30
          l_ankle_pitch: 30
      - move_s: 0.6  # inverted, legs over the trunk
        pause_s: 0.5
        joints_deg:
          r_shoulder_pitch: -175
          l_shoulder_pitch: -175
          r_hip_pitch: -10
          l_hip_pitch: -10
      - move_s: 0.3  # shift the right hand
        joints_deg:
          r_shoulder_pitch: -165
      - move_s: 0.3  # shift the left hand
        joints_deg:
          r_shoulder_pitch: -175
          l_shoulder_pitch: -165
      - move_s: 0.6  # fold down into the pike
        joints_deg:
          r_shoulder_pitch: -120
          l_shoulder_pitch: -120
          r_hip_pitch: -100
          l_hip_pitch: -100
          r_knee: 60
          l_knee: 60
          r_ankle_pitch: -20
          l_ankle_pitch: -20

  # Feet back under the hips, squat, stand.
  from_handstand:
    steps:
      - move_s: 0.6
        joints_deg: *hands_and_feet
      - move_s: 0.8
        joints_deg: *squat_pose
      - move_s: 0.8
        joints_deg: *half_squat
      - move_s: 0.8
        joints_deg: *walk_ready_pose

  # --- Hopping (Table I: in place, no displacement)
  # From walk_ready: crouch with the arms back, extend the legs as fast as the servos allow
  # with the feet kept flat under the trunk (hip + knee + ankle unchanged, so the push is along
  # the trunk and does not tip it) while the arms swing forward, tuck, land in the walk_ready
  # crouch. Repeats; the exit page lands safely. (In pybullet with the MX-28 speed limit the
  # feet barely leave the floor, like the paper's "insufficient torque".)
  in_place_hop:
    repeat: 3
    exit: walk_ready
    steps:
      - move_s: 0.4  # crouch, trunk upright, arms back
        joints_deg:
          r_shoulder_pitch: 30
          l_shoulder_pitch: 30
          r_hip_pitch: -60
          l_hip_pitch: -60
          r_knee: 110
          l_knee: 110
          r_ankle_pitch: -50
          l_ankle_pitch: -50
      - move_s: 0.08  # push off: legs extend, feet flat, arms swing forward
        joints_deg:
          r_shoulder_pitch: -30
          l_shoulder_pitch: -30
          r_hip_pitch: -10
          l_hip_pitch: -10
          r_knee: 20
          l_knee: 20
          r_ankle_pitch: -10
          l_ankle_pitch: -10
      - move_s: 0.1  # tuck the legs for landing
        joints_deg:
          r_shoulder_pitch: 0
          l_shoulder_pitch: 0
          r_hip_pitch: -40
          l_hip_pitch: -40
          r_knee: 80
          l_knee: 80
          r_ankle_pitch: -40
          l_ankle_pitch: -40
      - move_s: 0.4  # absorb the landing in the walk_ready crouch
        pause_s: 0.2
        joints_deg: *walk_ready_pose

  # Like in_place_hop with the trunk leaning 15 deg forward throughout, so the leg extension
  # pushes forward and up.
  forward_hop:
    repeat: 3
    exit: walk_ready
    steps:
      - move_s: 0.4  # crouch leaning 15 deg forward, arms back
        joints_deg:
          r_shoulder_pitch: 40
          l_shoulder_pitch: 40
          r_hip_pitch: -75
          l_hip_pitch: -75
          r_knee: 110
          l_knee: 110
          r_ankle_pitch: -50
          l_ankle_pitch: -50
      - move_s: 0.08  # push off along the lean, arms swing forward
        joints_deg:
          r_shoulder_pitch: -40
          l_shoulder_pitch: -40
          r_hip_pitch: -25
          l_hip_pitch: -25
          r_knee: 20
          l_knee: 20
          r_ankle_pitch: -10
          l_ankle_pitch: -10
      - move_s: 0.1  # swing the feet forward under the body for landing
        joints_deg:
          r_shoulder_pitch: -20
          l_shoulder_pitch: -20
          r_hip_pitch: -55
          l_hip_pitch: -55
          r_knee: 80
          l_knee: 80
          r_ankle_pitch: -35
          l_ankle_pitch: -35
      - move_s: 0.4
        pause_s: 0.2
        joints_deg: *walk_ready_pose
