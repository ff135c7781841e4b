# Tuned copy (issue 14): this file is rulebases/navigation.yaml as of commit 80bfb06 with the
# constants that `fuzzy-diag tune builtin:diagnostic_robot` moved (each note ends "tuned from A
# to B"); played by builtin:diagnostic_robot_tuned. Everything else must stay identical to the
# hand-tuned file: tests/test_tuned_hierarchy.py fails when the two drift apart (edit both, or
# re-run the tune).
schema_version: 1
name: navigation
description: >-
  Fault-point search navigation (paper Section 3.3), zero-order Takagi-Sugeno.
  steering = Table 1 (theta_fault x delta_theta; within 1 m of the fault's wall the
  table "Arrival", issue 10, steers for a square approach instead), traction = Table 2
  (theta_fault x delta_theta x d_boundary). steering is the commanded front-wheel angle
  in degrees (+ = left), traction the commanded longitudinal acceleration in m/s^2
  (docs/controller-contract.md: a constant traction a cruises at a * 1 s, so P6 = 0.10
  cruises at the desired 0.1 m/s). The paper gives no numbers for L1-L6, P1-P6, N1-N4 or
  for any breakpoint (its Figs. 7, 8, 10); the values below are our choices, each with
  its reason, to be tuned against simulations.
type: takagi_sugeno

operators: {and: product, or: max}
# Every input is covered by a complete partition, so some rule always fires; if none
# does (it cannot, short of a bug) go straight and coast.
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- steering levels (deg, commanded front-wheel angle; + = left, - = right) ----------
  # A ladder up to just under the steering lock atan(0.25/0.5) = 26.57 deg.
  # Turning radius R = 0.25 m / tan(level) is given in each note.
  L1: {value: 5.685, unit: deg, note: "gentle correction, R = 2.9 m: fault slightly off-axis while the nearest equipment lies elsewhere (Table 1 row L); tuned from 5 to 5.685 (tune diagnostic_robot)"}
  L2: {value: 11.8509, unit: deg, note: "R = 1.42 m: mild turn; with 6 deg the robot could not turn toward a fault at -60 deg along a wall (static scenario, fault behind the obstacle); tuned from 10 to 11.8509 (tune diagnostic_robot)"}
  L3: {value: 17.4675, unit: deg, note: "R = 0.93 m: moderate turn; the largest turn allowed when delta_theta is Large (suppressed steering); tuned from 15 to 17.4675 (tune diagnostic_robot)"}
  L4: {value: 19.4489, unit: deg, note: "R = 0.77 m: firm turn; tuned from 18 to 19.4489 (tune diagnostic_robot)"}
  L5: {value: 24.7263, unit: deg, note: "R = 0.62 m: strong turn; tuned from 22 to 24.7263 (tune diagnostic_robot)"}
  L6: {value: 26.5, unit: deg, note: "R = 0.50 m: the steering lock (26.57 deg) less 0.07 deg, as static avoidance's L3E (issue 10: was 25.0, R = 0.54 m). The world generator's fairness check (scenarios/fairness.py can_turn_away) lets a robot start where a turn at the full lock just clears the equipment; at 25 deg such robots (tuning worlds, seed 1600: e.g. static no. 71) met the boundary mid-turn and stopped. 26.5 is still holdable (the robot clamps at 26.57). Tuning worlds, seed 1600 (200 per family), clean success with the previous static avoidance: navigation 196 -> 198, static 180 -> 182, moving 160 -> 164, mixed 142 -> 145, no contact added"}
  # --- traction levels (m/s^2, commanded acceleration; cruise speed = level * 1 s) -----
  P6: {value: 0.100, unit: m/s^2, note: "cruises at the desired 0.1 m/s (paper Section 6); also a_max of the safety boundary"}
  P5: {value: 0.090, unit: m/s^2, note: "cruise 0.09 m/s (issue 5 tuning: was 0.085)"}
  P4: {value: 0.080, unit: m/s^2, note: "cruise 0.08 m/s (issue 5 tuning: was 0.070)"}
  P3: {value: 0.070, unit: m/s^2, note: "cruise 0.07 m/s (issue 5 tuning: was 0.055)"}
  P2: {value: 0.060, unit: m/s^2, note: "cruise 0.06 m/s (issue 5 tuning: was 0.040)"}
  P1: {value: 0.050, unit: m/s^2, note: "cruise 0.05 m/s: the slowest forward level. Raised with P2-P5 so that avoidance (Tables 4, 7 use P1-P3) keeps enough speed to turn: with tau = 1 s a level is a cruising speed and yaw rate = v tan(delta)/l, so at 0.025 m/s the robot could not get out of a head-on obstacle's way (moving-1 collided); creeping along the protection boundary at P1 is faster too, hence the weaker N levels below (issue 5 tuning: was 0.025)"}
  N1: {value: -0.010, unit: m/s^2, note: "lightest braking (HP/HN at VN): with the 1 s drag the robot still slows. Lowered with N2-N4: braking at VN with delta_theta M stopped the robot at rest before it had turned to the fault (stalls 30-35 cm off in the sweep); also Table 7's N1 'let it pass' braking left the robot standing in a crossing obstacle's path (moving-2) (issue 5 tuning: was -0.050)"}
  N2: {value: -0.020, unit: m/s^2, note: "braking (MP/MN at VN): light, so that the robot can still turn toward the fault while creeping to the boundary (see N1) (issue 5 tuning: was -0.100)"}
  N3: {value: -0.030, unit: m/s^2, note: "braking (SP/SN at VN): light (see N1) (issue 5 tuning: was -0.150)"}
  N4: {value: -0.100, unit: m/s^2, note: "hardest braking: fault dead ahead at the boundary; with D_VN = 0 it acts on the boundary itself (issue 5 tuning: was -0.200)"}
  N_GIVE: {value: -0.10, unit: m/s^2, note: "giving way to a moving obstacle (issue 10, eighth round; see the rule give_way: Present): static_avoidance.yaml's N_GIVE, the same brake for the same reason"}
  # --- d_boundary breakpoints (m, robot centre of mass to the nearest protection boundary,
  # which itself is 0.3 m in front of the equipment; 0 when on/inside it) --------------
  D_VN: {value: 0.0, unit: m, note: "VN fully true only on/inside the protection boundary (d_boundary = 0): the robot stops with its centre about on the boundary, the front ~9 cm from the equipment facing it. Was 0.02: the braking blend stopped the robot a few cm early, the sweep's mean final distance was 19.4 cm (> the paper's 18.7) (issue 5 tuning: was 0.02)"}
  D_N: {value: 0.10, unit: m, note: "N peak 0.10 m before the boundary (0.4 m from the equipment). Raised with D_M so that at ~0.17 m (static-2: start 0.5 m from the left wall) N dominates and Table 3 steers away from the equipment, as the paper reports; with 0.08/0.20 the F/M row (toward the fault, i.e. toward the wall) and the N row (away) cancelled and the robot drove into the obstacle (issue 5 tuning: was 0.08)"}
  D_M: {value: 0.45, unit: m, note: "M peak 0.45 m (see D_N: N must own ~0.15-0.2 m) (issue 5 tuning: was 0.20)"}
  D_F: {value: 0.65, unit: m, note: "F fully true beyond 0.65 m: free space, full speed (issue 5 tuning: was 0.40)"}
  # --- delta_theta breakpoints (deg, |wrap(theta_fault - theta_boundary)|, 0..180) ------
  DT_S: {value: 20.0, unit: deg, note: "S fully true below 20 deg: the fault is almost in the direction of the nearest equipment, turn freely to face it (issue 5 tuning: was 20.0)"}
  DT_M: {value: 40.0, unit: deg, note: "M peak 40 deg. Lowered with DT_L so that Large (creep on at P1, steering suppressed) holds down to ~65 deg (issue 5 tuning: was 50.0)"}
  DT_L: {value: 65.0, unit: deg, note: "L fully true from 65 deg (still 1 at 90, the paper's 'not on the nearest equipment'). Was 90: along the boundary with the fault ahead on the same wall (delta_theta 70-80) the M share braked the robot to a stop 1 m short (nav-c, nav-f stalled); 65 keeps boundary following going, as the paper describes for Fig. 26c/f (issue 5 tuning: was 90.0)"}

  # --- theta_boundary breakpoints (deg, bearing of the nearest equipment point, robot
  # frame; issue 10). The paper uses theta_boundary only through delta_theta; on worlds
  # nobody tuned for, the robot met a wall at an angle with delta_theta Large (the fault
  # elsewhere), steered toward the fault at the suppressed levels and crept on into the
  # equipment (issue 10, failure 1). Whether the equipment is AHEAD decides whether
  # boundary following is possible at all, so it is an input here. ---------------------
  TB_FRONT: {value: 60.0, unit: deg, note: "Front fully true within 60 deg of straight ahead: moving forward closes on the equipment at >= cos 60 = half the speed (issue 10). Narrower (45/75) let robots meet walls at 60-75 deg with the paper's suppressed steering: 86 % instead of 97 % arrivals on tuning worlds"}
  TB_SIDE: {value: 90.0, unit: deg, note: "Front false from 90 deg: abeam or behind, moving forward no longer closes on the equipment; Left/Right peak here (issue 10)"}
  TB_BACK: {value: 120.0, unit: deg, note: "Back fully true beyond 120 deg (issue 10)"}
  D_REACH: {value: 0.9, unit: m, note: "a full-lock U-turn (rear-axle radius 0.5 m, outer front corner 0.69 m from the turn centre) sweeps about 1.2 m to the side it turns to: with the protection boundary within 0.9 m the equipment is within reach of that turn (issue 10)"}
  D_OPEN: {value: 1.3, unit: m, note: "beyond 1.3 m from the protection boundary a U-turn toward the fault cannot reach the equipment (issue 10)"}
  BEHIND_SPAN_DEG: {value: 15.0, unit: deg, note: "how far past 90 deg the fault must lie before the equipment side decides the turn: fully from 105 deg (issue 10). Sixth round: was 30 (fully from 120). A fault just past abeam on the side of equipment within reach (a start 0.7 m from a fault on the wall beside it, facing away) weighed the equipment side at a third: the robot turned toward the fault, i.e. into that wall, met it at 45 deg 0.75 m short of the fault and stopped there for good (navigation-1700-0034); a full-lock turn toward the fault sweeps 1.2 m to that side wherever the fault lies past abeam. Tuning seeds (600 per family), clean success navigation / static / moving / mixed at 30 / 20 / 15 / 10 / 5: 593 / 575 / 575 / 555, 594 / 574 / 576 / 557, 595 / 575 / 578 / 559, 595 / 575 / 578 / 558, 595 / 576 / 578 / 557; obstacle contacts 8 / 8 / 8 / 9 / 9; at 15, 12 worlds became clean (stalls at a wall beside the fault, robots out of the open side, three timeouts), 3 got worse (static-1700-0052, static-1700-0104, mixed-1800-0030: now stalled 0.75-1.5 m off)"}
  # --- arrival (issue 10, our design; see the table "Arrival" below) ---------------------
  D_APPROACH: {value: 0.49958, unit: m, note: "the arrival steering is fully in charge within 0.6 m of the protection boundary, D = 0.9 m from the equipment: the circle from there that meets the wall square at the fault has radius D / sin(2 beta) >= 0.9 m, drivable (turning radius 0.5 m) whatever the fault's angle beta off the wall's normal (issue 10); tuned from 0.6 to 0.49958 (tune diagnostic_robot)"}
  D_AWAY: {value: 0.85728, unit: m, note: "beyond 1.0 m from the protection boundary Table 1 steers alone (issue 10); between, the two blend; tuned from 1 to 0.85728 (tune diagnostic_robot)"}
  K_ARRIVE: {value: 0.953, unit: deg/deg, note: "arrival steering: 1 deg of wheel angle per degree of heading error, full lock (L6) from L6 deg; 0.8 turned too late into the square approach on tuning worlds (one stall more in 79 failure-prone worlds, seed 1000); tuned from 1 to 0.953 (tune diagnostic_robot)"}
  K_KEEP: {value: 0.6, unit: "1", note: "fault behind: weight of the turn already under way (steering_prev at the lock counts 1) against the two preferences, which weigh -1..+1 (issue 10; see the table's comment). Below 1, so that a clear preference always wins"}
  TIE_DEG: {value: 3.0, unit: deg, note: "equipment within 3 deg of dead ahead: turning either way away from it is as good, so the tie goes to the side of the fault (issue 10)"}

inputs:
  theta_fault:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Seven sets over the front 180 deg, 30 deg apart, a Ruspini partition (neighbours
    # sum to 1; each set's peak has membership 0 in every other set). HP covers L..B
    # (90..180) and HN covers R..BSR (-90..-180) as in the paper.
    # HP/HN are trapezoids, not shoulders, so that what happens at the +-180 seam is
    # written here explicitly rather than left to how the engine wraps open-ended sides.
    # Tie at the back: with HP and HN both full at +-180 a T-S mean would cancel +L6 and
    # -L6 to no steering for a fault exactly behind, and the robot would drive away from
    # it for ever. Instead HP is fully true on 90..180 inclusive and reaches 1 deg past
    # +180 (to 181, i.e. -179 once wrapped), while HN starts at -180 and is full from
    # -179: the two cross in a 1-degree band (-180, -179). A fault exactly behind turns
    # the robot LEFT at full HP steering (the left-hand tie-break the paper uses for a
    # head-on obstacle, Section 6.3). Steering is zero only at -179.5, an unstable point:
    # any deviation grows into a full turn toward the fault. The partition still sums to
    # 1 everywhere.
    terms:
      HN: {shape: trapezoid, a: -180, b: -179, c: -90, d: -60}   # full R..BSR from -179; 0 exactly at -180 (tie-break above)
      MN: {shape: triangle, a: -90, b: -60, c: -30}              # peak -60 deg
      SN: {shape: triangle, a: -60, b: -30, c: 0}                # peak -30 deg
      Z:  {shape: triangle, a: -30, b: 0, c: 30}                 # peak 0: fault dead ahead; +-30 deg where SP/SN take over
      SP: {shape: triangle, a: 0, b: 30, c: 60}                  # peak +30 deg
      MP: {shape: triangle, a: 30, b: 60, c: 90}                 # peak +60 deg
      HP: {shape: trapezoid, a: 60, b: 90, c: 180, d: 181}       # full L..B (90..180), the back itself included; 0 from 181 = -179
  delta_theta:
    unit: deg
    range: {min: 0, max: 180}
    terms:
      S: {shape: left_shoulder, a: DT_S, b: DT_M}              # 1 below 20, 0 from 40
      M: {shape: triangle, a: DT_S, b: DT_M, c: DT_L}          # 20 / 40 / 65
      L: {shape: right_shoulder, a: DT_M, b: DT_L}             # 0 below 40, 1 from 65
  d_boundary:
    unit: m
    range: {min: 0, max: 5}
    terms:
      VN: {shape: left_shoulder, a: D_VN, b: D_N}              # 1 only at 0 (on/inside the boundary), 0 from 0.10 m
      N:  {shape: triangle, a: D_VN, b: D_N, c: D_M}           # 0 / 0.10 / 0.45 m
      M:  {shape: triangle, a: D_N, b: D_M, c: D_F}            # 0.10 / 0.45 / 0.65 m
      F:  {shape: right_shoulder, a: D_M, b: D_F}              # 0 below 0.45 m, 1 from 0.65 m
      # Issue 10, for the table "Arrival" only (Table 2 uses VN..F): within reach of the
      # square approach to the fault's wall, and beyond it (a Ruspini pair).
      Approach: {shape: left_shoulder, a: D_APPROACH, b: D_AWAY}   # 1 up to 0.6 m, 0 from 1.0 m
      Open:     {shape: right_shoulder, a: D_APPROACH, b: D_AWAY}  # 0 up to 0.6 m, 1 from 1.0 m

  theta_boundary:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Where the nearest equipment lies (issue 10): Front (moving forward closes on it),
    # Left / Right (abeam: boundary following), Back. A circular Ruspini partition.
    terms:
      Front: {shape: trapezoid, a: -TB_SIDE, b: -TB_FRONT, c: TB_FRONT, d: TB_SIDE}
      Left:  {shape: triangle, a: TB_FRONT, b: TB_SIDE, c: TB_BACK}
      Right: {shape: triangle, a: -TB_BACK, b: -TB_SIDE, c: -TB_FRONT}
      Back:  {shape: trapezoid, a: TB_SIDE, b: TB_BACK, c: 240, d: 270}   # 240 = -120, 270 = -90 once wrapped
  give_way:
    unit: "1"
    description: "1 when a moving obstacle closes on the robot that carrying on would meet and standing still lets by (controller.py, ObstacleAssessment.give_way; as static_avoidance.yaml's), else 0"
    range: {min: 0, max: 1}
    terms:
      Absent: {shape: left_shoulder, a: 0, b: 1}    # (not Yes/No: YAML 1.1 tools read those as booleans)
      Present: {shape: right_shoulder, a: 0, b: 1}

signals:
  steering_prev: {unit: deg, description: "the steering command of the previous control step (after equipment protection; 0 at the start): the fault-behind turn keeps its side across the reach blend (issue 10)"}

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}   # the steering lock; the levels stay inside it anyway
  traction:
    unit: m/s^2
    range: {min: -0.2, max: 0.1}       # N4 .. P6

rules:
  # Giving way in navigation too (issue 10, eighth round; our design). The controller
  # navigates while its priority obstacle, a still one, does not call for avoidance; a walker
  # on a collision course that is not the priority (less urgent by the urgency table than a
  # pillar beside the route) went unheeded: navigation drove on into its path, and static
  # avoidance's give-way (static_avoidance.yaml) was not running. Validation worlds (seed
  # 2100, mixed, never tuned on): walkers crossing from the side hit robots that were
  # navigating past a pillar, where standing at the start would have let them by (the
  # generator's fairness witness). Same signal, same brake as in static avoidance: with
  # give_way 1 this rule alone sets the traction (Table 2 holds only with give_way Absent),
  # the steering is unchanged; at 0 nothing changes. Tuning seeds 1600-1800 (600 per family):
  # unchanged on every family (a walker on course is the priority there whenever it matters);
  # seed 2100 (400 mixed worlds): clean 365 -> 366, obstacle contacts 14 -> 12.
  - if: {give_way: Present}
    then: {traction: N_GIVE}

tables:
  # Table 1 is the paper's for a fault in the front half (columns Z to MN). One departure
  # (issue 10), in the two tables "fault behind" below: the paper turns at L3 / L5 / L6
  # by delta_theta, toward the fault. On generated worlds a half-lock turn met side walls
  # that a full-lock turn would have cleared (failure 3), and a full turn toward a fault
  # behind the robot on the side of a wall within reach turns into that wall. Behind,
  # both ways round reach the fault, so: always L6; within turning reach of the
  # equipment away from it (toward the fault when the equipment is behind); beyond
  # reach toward the fault. Near the equipment, equipment_protection.yaml (the last stage
  # of every step) keeps the steering from pointing the robot into the equipment when the
  # fault lies elsewhere (delta_theta Large), where the paper's suppressed steering let
  # robots meet walls at an angle (failure 1).
  - name: Table 1
    output: steering
    columns: {input: theta_fault, terms: [Z, SP, SN, MP, MN]}
    rows:
      - when: {delta_theta: L}
        cells: {Z: 0, SP: +L1, SN: -L1, MP: +L2, MN: -L2}
      - when: {delta_theta: M, d_boundary: Open}
        cells: {Z: 0, SP: +L3, SN: -L3, MP: +L4, MN: -L4}
      - when: {delta_theta: S, d_boundary: Open}
        cells: {Z: 0, SP: +L4, SN: -L4, MP: +L5, MN: -L5}

  # Arrival (issue 10, our design; a departure from Table 1, whose rows M and S now hold
  # only beyond 1.0 m from the protection boundary, fully from 1.0 m, blending from 0.6 m).
  # Why: Table 1 steers toward the fault itself, so a robot that sees the fault on the
  # nearest equipment 40-60 deg off that wall's normal meets the protection boundary at
  # that angle; from there the footprint is 30-50 cm from the fault, and protection (which
  # must not let it advance toward the equipment) stops it: on the tuning worlds (seed
  # 1000) 4/100 navigation, 18/100 static and 22/100 moving runs ended stalled at the
  # boundary, most of them like that. Here, with the fault on the nearest equipment
  # (delta_theta S or M) and the robot within 1.0 m of its protection boundary, the
  # steering aims the heading at 2 * theta_fault - theta_boundary: relative to the wall's
  # normal that is twice the fault's angle beta = theta_fault - theta_boundary, i.e. the
  # tangent of the circle through the robot and the fault that meets the wall square at
  # the fault (tangent-chord angle). Followed, beta shrinks in proportion to the distance
  # to the wall and the robot meets the boundary facing the wall, the fault close ahead:
  # the front centre ~9 cm from the wall, where Table 2's VN row S brakes it. Far from
  # the equipment (Open) Table 1 applies unchanged, so the Section 6 approaches are the
  # paper's until the last metre. The L row (fault elsewhere) is unchanged everywhere.
  - name: Arrival
    output: steering
    columns: {input: theta_fault, terms: [Z, SP, SN, MP, MN]}
    rows:
      - when: {delta_theta: S, d_boundary: Approach}
        cells: {Z: &arrive "max(-L6, min(L6, K_ARRIVE * wrap(2 * theta_fault - theta_boundary)))", SP: *arrive, SN: *arrive, MP: *arrive, MN: *arrive}
      - when: {delta_theta: M, d_boundary: Approach}
        cells: {Z: *arrive, SP: *arrive, SN: *arrive, MP: *arrive, MN: *arrive}

  # The fault behind (HP, HN): a full-lock turn, on one side or the other, never a mix.
  # Toward the fault, unless the fault is well behind (|theta_fault| > 90, fully from 120)
  # AND the equipment is within turning reach (d_boundary below 1.3 m, fully below 0.9 m):
  # then away from the equipment (its side: equipment dead ahead, toward the fault's
  # side). The two preferences are weighed in one expression whose sign is the turn:
  # written as a table of opposite full-lock cells, the T-S mean of "left" and "right"
  # where two cells overlap was no turn at all, and a generated robot drove straight out
  # of the cell away from a fault behind it.
  # The turn under way (issue 10, fifth round): + K_KEEP * (steering_prev / L6, clipped to
  # +-1) in the sign. Where the two preferences balance (the reach blend, d_boundary about
  # 1.1 m with the fault well behind) the sign flipped with every few centimetres the robot
  # moved toward or away from the wall: full lock left, full lock right, in turn, about
  # straight on: a sliding mode that drove robots parallel to the wall out of the cell's
  # open side (13 of the tuning worlds' stalls, 2 in navigation alone). Now the turn under
  # way keeps its side while the preference for the other is weaker than K_KEEP. Tuning
  # seeds (600 per family), clean success navigation / static / moving / mixed: K_KEEP 0
  # (before) 591 / 571 / 566 / 547; 0.3 592 / 574 / 569 / 547; 0.4 593 / 573 / 569 / 548;
  # 0.5 593 / 575 / 569 / 548; 0.6 593 / 575 / 569 / 546; 0.8 593 / 576 / 569 / 547; 1.0
  # 589 / 573 / 565 / 545 (a robot can then keep a wrong turn for good); no contact added.
  # 0.6 rather than 0.5: at 0.5 the sign cancels exactly at d_boundary = 1.0 m (0.5 + 1.5 -
  # 2), where float and double arithmetic decide it differently (the generated C's float
  # build, tests/test_codegen.py).
  - name: Table 1 (fault behind)
    output: steering
    columns: {input: theta_fault, terms: [HP, HN]}
    rows:
      - cells:   # HP's fault side is +1 (left), HN's -1; HP owns -180 exactly (the seam tie-break above)
          HP: "side(1 + (side(TIE_DEG - theta_boundary) - 1) * min(1, max(0, (D_OPEN - d_boundary) / (D_OPEN - D_REACH))) * min(1, max(0, (abs(theta_fault) - 90) / BEHIND_SPAN_DEG)) + K_KEEP * max(-1, min(1, steering_prev / L6))) * L6"
          HN: "side(-1 + (side(-TIE_DEG - theta_boundary) + 1) * min(1, max(0, (D_OPEN - d_boundary) / (D_OPEN - D_REACH))) * min(1, max(0, (abs(theta_fault) - 90) / BEHIND_SPAN_DEG)) + K_KEEP * max(-1, min(1, steering_prev / L6))) * L6"

  # The paper's rows "N, M/S" and "VN, M/S" are written as one row per label with the
  # same cells: with OR = max, a row [M, S] fires at only 0.5 where S and M cross
  # (delta_theta = 35 deg) while the "any" rows above fire at full strength, which would
  # bias the weighted mean; separate rows add up to exactly the N (or VN) membership.
  - name: Table 2
    output: traction
    given: {give_way: Absent}
    columns: {input: theta_fault, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {d_boundary: F, delta_theta: any}
        cells: {Z: P6, SP: P5, SN: P5, MP: P4, MN: P4, HP: P3, HN: P3}
      - when: {d_boundary: M, delta_theta: any}
        cells: {Z: P5, SP: P4, SN: P4, MP: P3, MN: P3, HP: P2, HN: P2}
      - when: {d_boundary: N, delta_theta: L}
        cells: {Z: P2, SP: P2, SN: P2, MP: P2, MN: P2, HP: P2, HN: P2}
      - when: {d_boundary: N, delta_theta: M}
        cells: {Z: P4, SP: P3, SN: P3, MP: P2, MN: P2, HP: P1, HN: P1}
      - when: {d_boundary: N, delta_theta: S}
        cells: {Z: P4, SP: P3, SN: P3, MP: P2, MN: P2, HP: P1, HN: P1}
      - when: {d_boundary: VN, delta_theta: L}
        cells: {Z: P1, SP: P1, SN: P1, MP: P1, MN: P1, HP: P1, HN: P1}
      - when: {d_boundary: VN, delta_theta: M}
        cells: {Z: P1, SP: P1, SN: P1, MP: P1, MN: P1, HP: P1, HN: P1}
      - when: {d_boundary: VN, delta_theta: S}
        cells: {Z: N4, SP: N3, SN: N3, MP: N2, MN: N2, HP: N1, HN: N1}

# Control surfaces for `fuzzy-diag plot surfaces` (compare with the paper's design
# principles, Section 3.3.2): steering grows with the fault angle and is damped when
# delta_theta is Large; traction falls near the boundary unless delta_theta is Large.
surfaces:
  - name: Table 1 steering over fault angle and delta_theta
    output: steering
    x: theta_fault
    y: delta_theta
    fixed: {d_boundary: 1.0, theta_boundary: 180.0, steering_prev: 0.0, give_way: 0.0}
  - name: Table 2 traction over fault angle and boundary distance (fault on the nearest equipment)
    output: traction
    x: theta_fault
    y: d_boundary
    fixed: {delta_theta: 10.0, theta_boundary: 10.0, steering_prev: 0.0, give_way: 0.0}
  - name: Table 2 traction over fault angle and boundary distance (fault elsewhere)
    output: traction
    x: theta_fault
    y: d_boundary
    fixed: {delta_theta: 120.0, theta_boundary: 150.0, steering_prev: 0.0, give_way: 0.0}
