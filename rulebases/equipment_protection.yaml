schema_version: 1
name: equipment_protection
description: >-
  Equipment protection, the last stage of every control step (issue 10; our design, the
  paper has no such stage). Whichever controller ran (navigation, static or dynamic
  avoidance), its steering and traction come in as the signals steering_in and
  traction_in, and go out unchanged unless the robot is on or inside the protection
  boundary (d_boundary = 0, paper Section 3.3.1) with the equipment ahead of it, where
  the traction is capped at a firm brake, or at a creep while the robot turns away from
  equipment that lies obliquely ahead (from 45 deg off the heading a full-lock turn away
  clears it). Why a stage of its own: the paper writes
  equipment protection into each table (Table 2 VN rows, Table 3 N/VN rows, Tables 6 and
  7's d_boundary rule), and a zero-order T-S output is a weighted MEAN of every rule that
  fires, so any other rule firing beside a protection rule pulls the result back toward
  forward traction. On generated worlds the robot crossed the boundary at an angle and
  crept on into the equipment at 1-5 cm/s (issue 10, failures 1 and 2; Table 2's 'VN, L
  -> P1' and Table 4's 'VN, L -> P1..P4' keep a robot going forward inside the boundary
  whichever way it faces). Here no combination of the other files' inputs can change the
  cap: where Inside and Ahead are fully true only the capping rule fires. Steering always
  passes through: with no reverse gear, turning needs forward motion, so turning away is
  the other controllers' job, before the boundary.
  Steering: in navigation, and in avoidance while the obstacle is abeam or behind, where
  the fault lies elsewhere (delta_theta Large), the stage also keeps the robot from
  pointing into near equipment: with the equipment ahead
  within turning reach it turns the robot to parallel, away from the equipment; with the
  equipment beside and Near it lets no steering bring the nose in beyond parallel. The
  paper's navigation suppresses steering for delta_theta Large so that the robot follows
  the boundary; on generated worlds robots met the equipment at an angle with the fault
  elsewhere, steered toward it at the suppressed levels and crept into the wall
  (failure 1), and static avoidance, which steers only by the obstacle, drove a robot
  straight at a wall once the obstacle was beside it. Inside the boundary with the
  equipment shallowly ahead it does so in avoidance too, unless the obstacle is within
  30-60 deg of ahead (stall cause D, see the steering rules). A stopped robot must always
  have a way to move again where moving is safe: no blend of brake and creep may hold it
  where the creep alone is clean (stall cause C, STEEP_DEG).
type: takagi_sugeno

operators: {and: product, or: max}
# Both partitions below are complete, so some rule always fires.
on_no_rule_fired: {action: error}
on_out_of_range: clip

constants:
  IN_M: {value: 0.02, unit: m, note: "Inside fully true on/inside the protection boundary (d_boundary = 0) and false from 2 cm before it: the cap is a backstop for the boundary itself, not a second, earlier stop line (navigation's N4 row already stops a robot approaching a fault on the equipment ahead; an earlier cap stopped those robots short of the fault)"}
  HEAD_ON_DEG: {value: 45.0, unit: deg, note: "equipment within 45 deg of straight ahead: HeadOn fully true (false from STEEP_DEG). From the boundary a creep at P_ESCAPE turning away at full lock keeps 5.6 cm from a wall 45 deg off the heading, 3.1 cm at 40 deg (tests/test_protection_escape.py, the robot model): below 45 deg the escape is not clean, so the robot must stop"}
  STEEP_DEG: {value: 50.0, unit: deg, note: "equipment 50-65 deg off the heading: Steep fully true (creep out while turning hard away). Issue 10 (was 55): the HeadOn-Steep blend was a dead end. Its traction is a weighted mean of the brake N_CAP (weight h, HeadOn) and the creep P_ESCAPE (1 - h), which is <= 0 for h >= 1/3; with no reverse gear a robot that stopped anywhere in the blend with h >= 1/3 (45-51.7 deg at 55) stayed stopped for good. Narrowing the blend to 45-50 leaves that band 45-48.3 deg. From 50 deg the creep is clean with the least steering that counts as turning hard away (HARD_AWAY_DEG 20: 5.4 cm; full lock 7.8 cm; tests/test_protection_escape.py). Tuning seeds 1600-1800 (600 worlds per family), clean success at 55 / 52 / 50 / 48: navigation 590 / 590 / 591 / 592, static 564 / 564 / 564 / 564, moving 555 / 557 / 558 / 558, mixed 522 / 525 / 529 / 529, obstacle and equipment contacts unchanged (0 equipment); at 46 a robot creeping out of a corner met the other wall (seed 1600 mixed 146)"}
  SHALLOW_DEG: {value: 75.0, unit: deg, note: "equipment 75-82 deg off the heading: Shallow fully true (Steep falls from 65 to 75): the nose points into the equipment by less than 15 deg, a gentle turn away is enough"}
  ALONG_DEG: {value: 82.0, unit: deg, note: "from 82 deg Clear rises, fully true at 90 (abeam or behind: moving forward no longer closes on the equipment)"}
  HARD_AWAY_DEG: {value: 20.0, unit: deg, note: "from a Steep angle, 20 deg or more of steering away counts as turning away (HardRight/HardLeft fully true, false below 10 deg): the servo reaches the lock in 0.1 s more"}
  SOFT_AWAY_DEG: {value: 5.0, unit: deg, note: "from a Shallow angle, 5 deg or more of steering away counts as turning away (Right/Left fully true, false below 2 deg)"}
  REACH_FULL_M: {value: 0.45, unit: m, note: "equipment ahead counts as within turning reach up to 0.45 m from the protection boundary (navigation's M peak), not at all beyond 0.65 m (its F): a head-on robot needs about 0.35 m before the boundary to turn to parallel at full lock"}
  REACH_NONE_M: {value: 0.65, unit: m, note: "see REACH_FULL_M"}
  CLOSE_FULL_M: {value: 0.25, unit: m, note: "equipment beside counts as close up to 0.25 m from the protection boundary (the standoff), not at all beyond 0.50 m"}
  CLOSE_NONE_M: {value: 0.50, unit: m, note: "see CLOSE_FULL_M"}
  STANDOFF_M: {value: 0.25, unit: m, note: "boundary following keeps the centre about 0.25 m outside the protection boundary: from there a turn of 50-60 deg toward a fault on that equipment (R = 0.5 m sweeps 0.18-0.25 m sideways) meets the boundary nose first. Followed ON the boundary, the turn-in was impossible and robots stopped parallel to the wall 30-40 cm from the fault (generated worlds)"}
  STANDOFF_GAIN: {value: 100.0, unit: deg/m, note: "how far the heading may point in (outside the standoff) or must point out (inside it): 10 deg per 0.1 m"}
  ALIGN_GAIN: {value: 1.5, unit: deg/deg, note: "steering per degree that the heading points into the equipment beyond parallel (theta_boundary off +-90): full lock from 17 deg; at 0.05 m/s the heading settles in about l / (v K) = 3 s"}
  TIE_DEG: {value: 3.0, unit: deg, note: "equipment within 3 deg of dead ahead: turning either way away from it is as good, so the tie goes to the side of the fault"}
  LOCK_DEG: {value: 26.5, unit: deg, note: "the turn-away steering is held within +-26.5 deg (navigation's L6, the lock less 0.07 deg; issue 10: was 25, see navigation.yaml L6)"}
  DT_M: {value: 40.0, unit: deg, note: "as navigation.yaml: Large begins here"}
  DT_L: {value: 65.0, unit: deg, note: "as navigation.yaml: Large fully true from here (the fault is not where the nearest equipment is)"}
  TB_FRONT: {value: 60.0, unit: deg, note: "as navigation.yaml: equipment Front fully true within 60 deg of ahead"}
  TB_SIDE: {value: 90.0, unit: deg, note: "as navigation.yaml: Front false from 90 deg; Left/Right peak"}
  TB_BACK: {value: 120.0, unit: deg, note: "as navigation.yaml: Back fully true beyond 120 deg"}
  OBS_AHEAD_DEG: {value: 60.0, unit: deg, note: "in avoidance the stage steers only while the obstacle is not ahead: Ahead fully true within 60 deg"}
  OBS_WAY_DEG: {value: 30.0, unit: deg, note: "inside the boundary with the equipment shallowly ahead (issue 10, stall cause D): an obstacle within 30 deg of ahead is in the way of the turn to parallel (the avoiding controller steers), AheadInTheWay fully true"}
  OBS_CLEAR_DEG: {value: 60.0, unit: deg, note: "from 60 deg off the heading the obstacle is aside (blending in from 30): the turn to parallel (at most 25 deg of heading from a Shallow angle) leaves it beside, so this stage turns the robot to parallel and lets it creep. Tuning seeds 1600-1800, OBS_WAY_DEG / OBS_CLEAR_DEG 15/30, 30/45, 45/60 (before the NB change of dynamic_avoidance.yaml): static 568 / 568 / 567, moving 560 / 560 / 560, mixed 534 / 534 / 533, obstacle contacts 17 / 16 / 16; 30/45 and 30/60 after it: static 568 / 567, moving 562 / 562, mixed 537 / 536, contacts 14 / 14. 60, not 45: with the extra breakpoints at +-45 the rule table no longer fits the engine's sparse path (fuzzyspec/sparse_path.py MAX_TABLE_ENTRIES; tests/test_sparse_path.py); 60 is the Ahead plateau's own end"}
  OBS_BESIDE_DEG: {value: 90.0, unit: deg, note: "Behind fully true from 90 deg: an obstacle abeam or behind cannot be turned into"}
  N_CAP: {value: -0.10, unit: m/s^2, note: "the cap: navigation's hardest brake N4. From 0.05 m/s (the slowest forward level) the robot stops within about 1 cm (v' = a - v / 1 s), from 0.1 m/s within about 3 cm; the footprint is 6.5-8.5 cm from the equipment with its centre on the boundary"}
  P_ESCAPE: {value: 0.05, unit: m/s^2, note: "the most traction allowed while turning away from an oblique wall inside the boundary: P1, the slowest forward level (a creep; the turn's geometry, not its speed, decides the clearance)"}

inputs:
  d_boundary:
    unit: m
    range: {min: 0, max: 5}
    terms:
      Inside:  {shape: left_shoulder, a: 0, b: IN_M}
      Outside: {shape: right_shoulder, a: 0, b: IN_M}
      Reach:   {shape: left_shoulder, a: REACH_FULL_M, b: REACH_NONE_M}    # for equipment ahead
      Beyond:  {shape: right_shoulder, a: REACH_FULL_M, b: REACH_NONE_M}
      Close:   {shape: left_shoulder, a: CLOSE_FULL_M, b: CLOSE_NONE_M}    # for equipment beside
      Apart:   {shape: right_shoulder, a: CLOSE_FULL_M, b: CLOSE_NONE_M}
  theta_boundary:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:    # a circular Ruspini partition
      HeadOn:       {shape: trapezoid, a: -STEEP_DEG, b: -HEAD_ON_DEG, c: HEAD_ON_DEG, d: STEEP_DEG}
      SteepLeft:    {shape: trapezoid, a: HEAD_ON_DEG, b: STEEP_DEG, c: 65, d: SHALLOW_DEG}
      ShallowLeft:  {shape: trapezoid, a: 65, b: SHALLOW_DEG, c: ALONG_DEG, d: 90}
      Clear:        {shape: trapezoid, a: ALONG_DEG, b: 90, c: 270, d: 278}   # 270 = -90, 278 = -82 once wrapped
      ShallowRight: {shape: trapezoid, a: -90, b: -ALONG_DEG, c: -SHALLOW_DEG, d: -65}
      SteepRight:   {shape: trapezoid, a: -SHALLOW_DEG, b: -65, c: -STEEP_DEG, d: -HEAD_ON_DEG}
      # For steering, navigation's four sectors (a second Ruspini partition of the same input)
      Front: {shape: trapezoid, a: -TB_SIDE, b: -TB_FRONT, c: TB_FRONT, d: TB_SIDE}
      Left:  {shape: triangle, a: TB_FRONT, b: TB_SIDE, c: TB_BACK}
      Right: {shape: triangle, a: -TB_BACK, b: -TB_SIDE, c: -TB_FRONT}
      Back:  {shape: trapezoid, a: TB_SIDE, b: TB_BACK, c: 240, d: 270}   # 240 = -120, 270 = -90 once wrapped
  theta_obs:
    unit: deg
    description: "bearing of the obstacle being avoided, robot frame (180 when there is none)"
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      Ahead:  {shape: trapezoid, a: -OBS_BESIDE_DEG, b: -OBS_AHEAD_DEG, c: OBS_AHEAD_DEG, d: OBS_BESIDE_DEG}
      Behind: {shape: trapezoid, a: OBS_AHEAD_DEG, b: OBS_BESIDE_DEG, c: 270, d: 300}   # 270 = -90, 300 = -60 once wrapped
      # A second partition, for a shallow wall inside the boundary (issue 10, stall cause D)
      AheadInTheWay:    {shape: trapezoid, a: -OBS_CLEAR_DEG, b: -OBS_WAY_DEG, c: OBS_WAY_DEG, d: OBS_CLEAR_DEG}
      AheadAsideLeft:   {shape: trapezoid, a: OBS_WAY_DEG, b: OBS_CLEAR_DEG, c: OBS_AHEAD_DEG, d: OBS_BESIDE_DEG}
      AheadAsideRight:  {shape: trapezoid, a: -OBS_BESIDE_DEG, b: -OBS_AHEAD_DEG, c: -OBS_CLEAR_DEG, d: -OBS_WAY_DEG}
  delta_theta:
    unit: deg
    range: {min: 0, max: 180}
    terms:
      NotL: {shape: left_shoulder, a: DT_M, b: DT_L}
      L:    {shape: right_shoulder, a: DT_M, b: DT_L}     # as navigation.yaml's L: the fault is not where the nearest equipment is
  steering_in:
    unit: deg
    description: "the steering the active controller asked for (+ = left)"
    range: {min: -26.57, max: 26.57}
    terms:
      HardRight:    {shape: left_shoulder, a: -HARD_AWAY_DEG, b: -10}
      NotHardRight: {shape: right_shoulder, a: -HARD_AWAY_DEG, b: -10}
      HardLeft:     {shape: right_shoulder, a: 10, b: HARD_AWAY_DEG}
      NotHardLeft:  {shape: left_shoulder, a: 10, b: HARD_AWAY_DEG}
      Right:        {shape: left_shoulder, a: -SOFT_AWAY_DEG, b: -2}
      NotRight:     {shape: right_shoulder, a: -SOFT_AWAY_DEG, b: -2}
      Left:         {shape: right_shoulder, a: 2, b: SOFT_AWAY_DEG}
      NotLeft:      {shape: left_shoulder, a: 2, b: SOFT_AWAY_DEG}

signals:
  theta_fault: {unit: deg, description: "fault azimuth, robot frame (only the sign of a tie)"}
  traction_in: {unit: m/s^2, description: "the traction the active controller asked for"}

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}
  traction:
    unit: m/s^2
    range: {min: -0.2, max: 0.1}

rules:
  # ---- steering: a partition of (mode, equipment bearing, distance, delta_theta) ----------
  # In avoidance with the obstacle ahead the avoiding controller steers (turning away from
  # equipment there turned a robot squeezed between a wall ahead-right and an obstacle
  # ahead-left into the obstacle; the traction cap below still holds it off the
  # equipment). With the obstacle abeam or behind, the stage steers as in navigation
  # (static avoidance steers 0 for an obstacle beside, and drove a robot onto a wall).
  # Issue 10, stall cause D (our design): inside the boundary with the equipment shallowly
  # ahead (65-90 deg off the heading) and the obstacle aside (60 deg or more off, blending
  # in from 30; still "Ahead" here), the stage steers the robot to parallel and lets it
  # creep (traction rules below): the robot was caught between a wall on one side and an
  # obstacle on the other, the fault ahead between them; static avoidance steered for the
  # fault (toward the wall), this stage judged the traction by that request and braked, and
  # a stopped robot never moved again (on the tuning seeds 1600-1800, 9 of 2,400 worlds;
  # all 9 now arrive clean, no contact added, nothing lost; at OBS_CLEAR_DEG 45, 11). From
  # a Shallow angle the turn to parallel is at most 25 deg of heading: it leaves an
  # obstacle 60 deg or more off the heading beside the robot. The same
  # rule at Steep angles (a turn of up to 40 deg) won 4 more worlds but turned 2 robots into
  # the obstacle aside (stalls became collisions), so Steep keeps the old rule.
  # OBS_WAY_DEG and OBS_CLEAR_DEG give the measurements of the split.
  - if: {theta_obs: Ahead, d_boundary: Outside}
    then: {steering: steering_in}
  - if: {theta_obs: Ahead, d_boundary: Inside, theta_boundary: [HeadOn, SteepLeft, SteepRight, Clear]}
    then: {steering: steering_in}
  - if: {theta_obs: AheadInTheWay, d_boundary: Inside, theta_boundary: [ShallowLeft, ShallowRight]}
    then: {steering: steering_in}
  - if: {theta_obs: [AheadAsideLeft, AheadAsideRight], d_boundary: Inside, theta_boundary: ShallowLeft}
    then: {steering: "min(steering_in, max(-LOCK_DEG, ALIGN_GAIN * (theta_boundary - TB_SIDE)))"}
    note: "equipment shallowly front-left, the obstacle aside: turn to parallel at least (stall cause D)"
  - if: {theta_obs: [AheadAsideLeft, AheadAsideRight], d_boundary: Inside, theta_boundary: ShallowRight}
    then: {steering: "max(steering_in, min(LOCK_DEG, ALIGN_GAIN * (theta_boundary + TB_SIDE)))"}
    note: "mirror of the rule above"
  - if: {theta_obs: Behind, theta_boundary: Front, d_boundary: Beyond}
    then: {steering: steering_in}
  - if: {theta_obs: Behind, theta_boundary: Front, d_boundary: Reach, delta_theta: NotL}
    then: {steering: steering_in}
    note: "the fault may be on the equipment ahead: the controller approaches it"
  - if: {theta_obs: Behind, theta_boundary: Front, d_boundary: Reach, delta_theta: L}
    then: {steering: "max(-LOCK_DEG, min(LOCK_DEG, ALIGN_GAIN * (theta_boundary + TB_SIDE * side(TIE_DEG * sgn(theta_fault) - theta_boundary))))"}
    note: "equipment ahead within reach, the fault elsewhere: turn to parallel, away from the equipment (ties: toward the fault's side)"
  - if: {theta_obs: Behind, theta_boundary: Left, d_boundary: Apart}
    then: {steering: steering_in}
  - if: {theta_obs: Behind, theta_boundary: Left, d_boundary: Close, delta_theta: NotL}
    then: {steering: steering_in}
  - if: {theta_obs: Behind, theta_boundary: Left, d_boundary: Close, delta_theta: L}
    then: {steering: "min(steering_in, ALIGN_GAIN * (theta_boundary - TB_SIDE + STANDOFF_GAIN * (d_boundary - STANDOFF_M)))"}
    note: "equipment close on the left, the fault elsewhere: follow it at the standoff (nose in by at most STANDOFF_GAIN x the distance beyond it, out by as much inside it)"
  - if: {theta_obs: Behind, theta_boundary: Right, d_boundary: Apart}
    then: {steering: steering_in}
  - if: {theta_obs: Behind, theta_boundary: Right, d_boundary: Close, delta_theta: NotL}
    then: {steering: steering_in}
  - if: {theta_obs: Behind, theta_boundary: Right, d_boundary: Close, delta_theta: L}
    then: {steering: "max(steering_in, ALIGN_GAIN * (theta_boundary + TB_SIDE - STANDOFF_GAIN * (d_boundary - STANDOFF_M)))"}
    note: "mirror of the rule above"
  - if: {theta_obs: Behind, theta_boundary: Back}
    then: {steering: steering_in}
  # ---- traction ----------------------------------------------------------------------------
  - if: {d_boundary: Outside}
    then: {traction: traction_in}
  - if: {d_boundary: Inside, theta_boundary: Clear}
    then: {traction: traction_in}
    note: "boundary following: moving along or away from the equipment"
  - if: {d_boundary: Inside, theta_boundary: HeadOn}
    then: {traction: "min(traction_in, N_CAP)"}
    note: "never advance toward the equipment ahead from inside the protection boundary"
  # Oblique equipment inside the boundary: creep out while turning away from it, else brake.
  # "Turning away" is either what the active controller asked for (steering_in) or what this
  # stage itself commands: in navigation, and in avoidance with the obstacle abeam or behind,
  # with the fault elsewhere (delta_theta L) the steering rules above turn the robot toward
  # parallel at 22 deg or more away from the equipment (at Steep and Shallow bearings). Issue
  # 10 (arrive): judged by steering_in alone, a robot that this stage was turning hard away
  # from the wall was braked because navigation had asked for a mild turn (-5 deg toward a
  # fault along the wall); it stopped, and a stopped robot cannot turn: 2 of 4 stalls on the
  # navigation tuning worlds (seed 1000, worlds 29 and 88), stopped 0.5-1.3 m from the fault.
  - if: {d_boundary: Inside, theta_boundary: SteepLeft, steering_in: HardRight}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment steeply front-left, turning hard away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: SteepLeft, steering_in: NotHardRight, theta_obs: Behind, delta_theta: L}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment steeply front-left, this stage turning the robot hard away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: SteepLeft, steering_in: NotHardRight, theta_obs: Ahead}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: SteepLeft, steering_in: NotHardRight, theta_obs: Behind, delta_theta: NotL}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: ShallowLeft, steering_in: Right}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment shallowly front-left, turning away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: ShallowLeft, steering_in: NotRight, theta_obs: Behind, delta_theta: L}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment shallowly front-left, this stage turning the robot away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: ShallowLeft, steering_in: NotRight, theta_obs: AheadInTheWay}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: ShallowLeft, steering_in: NotRight, theta_obs: [AheadAsideLeft, AheadAsideRight]}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "the obstacle aside (60 deg or more off the heading): this stage turns the robot to parallel, creep out (stall cause D)"
  - if: {d_boundary: Inside, theta_boundary: ShallowLeft, steering_in: NotRight, theta_obs: Behind, delta_theta: NotL}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: SteepRight, steering_in: HardLeft}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment steeply front-right, turning hard away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: SteepRight, steering_in: NotHardLeft, theta_obs: Behind, delta_theta: L}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment steeply front-right, this stage turning the robot hard away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: SteepRight, steering_in: NotHardLeft, theta_obs: Ahead}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: SteepRight, steering_in: NotHardLeft, theta_obs: Behind, delta_theta: NotL}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: ShallowRight, steering_in: Left}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment shallowly front-right, turning away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: ShallowRight, steering_in: NotLeft, theta_obs: Behind, delta_theta: L}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "equipment shallowly front-right, this stage turning the robot away from it: creep out"
  - if: {d_boundary: Inside, theta_boundary: ShallowRight, steering_in: NotLeft, theta_obs: AheadInTheWay}
    then: {traction: "min(traction_in, N_CAP)"}
  - if: {d_boundary: Inside, theta_boundary: ShallowRight, steering_in: NotLeft, theta_obs: [AheadAsideLeft, AheadAsideRight]}
    then: {traction: "min(traction_in, P_ESCAPE)"}
    note: "the obstacle aside (60 deg or more off the heading): this stage turns the robot to parallel, creep out (stall cause D)"
  - if: {d_boundary: Inside, theta_boundary: ShallowRight, steering_in: NotLeft, theta_obs: Behind, delta_theta: NotL}
    then: {traction: "min(traction_in, N_CAP)"}

surfaces:
  - name: Traction cap over equipment bearing and boundary distance (cruise asked for, no steering)
    output: traction
    x: theta_boundary
    y: d_boundary
    fixed: {steering_in: 0.0, traction_in: 0.1, delta_theta: 90.0, theta_fault: 90.0, theta_obs: 180.0}
  - name: Traction cap over equipment bearing and steering, on the boundary (cruise asked for)
    output: traction
    x: theta_boundary
    y: steering_in
    fixed: {d_boundary: 0.0, traction_in: 0.1, delta_theta: 90.0, theta_fault: 90.0, theta_obs: 180.0}
  - name: Steering near equipment over its bearing and distance (fault elsewhere, none asked for)
    output: steering
    x: theta_boundary
    y: d_boundary
    fixed: {steering_in: 0.0, traction_in: 0.1, delta_theta: 120.0, theta_fault: 30.0, theta_obs: 180.0}
