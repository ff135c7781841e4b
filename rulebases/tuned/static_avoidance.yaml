# Tuned copy (issue 14): this file is rulebases/static_avoidance.yaml as of commit 80bfb06 with the
# constants that `fuzzy-diag tune builtin:diagnostic_robot` moved (each note ends "tuned from A
# to B"); played by builtin:diagnostic_robot_tuned. Everything else must stay identical to the
# hand-tuned file: tests/test_tuned_hierarchy.py fails when the two drift apart (edit both, or
# re-run the tune).
schema_version: 1
name: static_avoidance
description: >-
  Static-obstacle avoidance (paper Section 4.1), zero-order Takagi-Sugeno.
  steering: S level -> 0; PC level -> Table 3; E level -> Table 3 with the enhanced
  levels L1E-L3E. traction: S level -> P5; PC level -> Table 4; E level -> Table 4 with
  reduced forward levels P1E-P5E and stronger braking N1E. The paper says only that the
  E outputs are "enhanced" (more steering, less traction, more braking); the E levels are
  written as their own rules (tables below), not computed in code, and their values are
  our choice. Inputs: breached = d_obs / R_safe_sta (d_obs the clearance between the
  robot footprint and the obstacle surface, see diagnostic_robot.yaml), theta_obs the
  obstacle bearing (the paper's theta_sta_obs), d_boundary and delta_theta as in
  navigation.yaml (same partitions).
  Z, SP and SN columns (issue 10, our design; departs from Table 3): the sign of the
  steering is the signal pass_side (+1: pass the obstacle on its left, -1: its right),
  chosen once per avoidance episode by the controller (scenarios/preprocessing.py
  static_pass_side) and kept until the robot is back in navigation. Why: the paper's Z
  cells are sgn(theta_fault) in rows F/M and -sgn(theta_boundary) in rows N/VN; between
  the rows (d_boundary 0.10-0.45 m) both fire and, with opposite signs, their weighted
  mean is about 0: static-3 drove straight into its pillar. Between the Z column and
  SP/SN (obstacle 0-30 deg off) Z's "toward the fault" and SP/SN's "away from the
  obstacle" cancelled the same way (a generated world, seed 1001 no. 55, hit its
  obstacle). And the paper's "away from the obstacle" in SP/SN drove the robot into the
  gap between an obstacle and a wall too narrow to pass (issue 10, failure mode 4). One
  signed choice for the whole forward sector removes the cancellation and lets the choice
  see the walls. pass_side is, in order: the natural side (away from the obstacle's
  bearing, the smaller turn) when the fault's direction lies beyond the obstacle on that
  side, clear of it; the only open side when an equipment wall closes the other (gap
  between the obstacle and the wall narrower than protection margin + half the robot's
  width + 5 cm + 10 cm to steer, preprocessing.PASS_GAP_SLACK_M); the natural side
  when the obstacle is 5 deg or more off the heading;
  else the fault's side of the obstacle, sgn(theta_fault - theta_obs) with 0 read as
  left (the paper's Z cell; relative to the obstacle so that turning does not flip it,
  the left tie the paper reports for its head-on case, 6.3). With the natural side
  chosen (no wall, obstacle off-axis) the SP/SN cells are exactly the paper's -L2/+L2;
  passing across the obstacle's front (pass_side toward its bearing, chosen only when a
  turn that way clears it) they are L3 toward pass_side: the crossing needs the hardest
  turn (at L2 a generated world, seed 1000 no. 73, turned too wide and hit its obstacle);
  written linearly in pass_side (+-1), e.g. SP (L3 - L2)/2 + pass_side (L3 + L2)/2 = -L2 or
  +L3, so that exporters without min/max (fuzzylite) read them;
  the Z cell is the paper's sgn(theta_fault) * L3 whenever the fault lies on the natural
  side. MP/MN/HP/HN (the obstacle beside the robot) depart from the paper's cells too
  (issue 10, second round; reasons and measurements above the tables): they steer toward
  the fault, never toward the obstacle (HP/HN: unless a full-lock turn that way clears it,
  the input turn_clearance, issue 10, fifth round), so theta_fault is read again, as a
  signal; theta_boundary is not (it enters pass_side).
type: takagi_sugeno

operators: {and: product, or: max}
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- steering levels (deg, commanded front-wheel angle, + = left) -------------------
  # Avoidance levels are larger than the navigation ones: L3 must swing the robot round a
  # 0.2 m obstacle dead ahead that is only about R_safe (0.50 m, diagnostic_robot.yaml) away.
  L1: {value: 11.092, unit: deg, note: "obstacle well off-axis (MP/MN): mild turn away, R = 1.42 m (issue 5 tuning: was 8.0); tuned from 10 to 11.092 (tune diagnostic_robot)"}
  L2: {value: 20.5769, unit: deg, note: "obstacle slightly off-axis (SP/SN): firm turn away, R = 0.87 m (issue 5 tuning: was 14.0); tuned from 16 to 20.5769 (tune diagnostic_robot)"}
  L3: {value: 26.0172, unit: deg, note: "obstacle dead ahead: strong turn, R = 0.56 m. Raised from 20 with L1, L2: static-2 (obstacle dead ahead, equipment 0.5 m to the left) needs the full right turn to pass at >= 5 cm (issue 5 tuning: was 20.0); tuned from 24 to 26.0172 (tune diagnostic_robot)"}
  L1E: {value: 13.1511, unit: deg, note: "E level of L1: about 1.3 x L1 (issue 5 tuning: was 11.0); tuned from 13 to 13.1511 (tune diagnostic_robot)"}
  L2E: {value: 26.245, unit: deg, note: "E level of L2: about 1.3 x L2 (issue 5 tuning: was 19.0); tuned from 21 to 26.245 (tune diagnostic_robot)"}
  L3E: {value: 26.5, unit: deg, note: "E level of L3: the steering lock (26.57 deg) less 0.07 deg (issue 5 tuning: was 26.0)"}
  # --- traction levels (m/s^2; cruise speed = level * 1 s). P1-P5 and N1 have the same
  # values as the same names in navigation.yaml, so a level means the same speed in
  # every controller. --------------------------------------------------------------------
  P5: {value: 0.090, unit: m/s^2, note: "cruise 0.09 m/s (issue 5 tuning: was 0.085)"}
  P4: {value: 0.080, unit: m/s^2, note: "cruise 0.08 m/s (issue 5 tuning: was 0.070)"}
  P3: {value: 0.070, unit: m/s^2, note: "cruise 0.07 m/s (issue 5 tuning: was 0.055)"}
  P2: {value: 0.060, unit: m/s^2, note: "cruise 0.06 m/s (issue 5 tuning: was 0.040)"}
  P1: {value: 0.050, unit: m/s^2, note: "cruise 0.05 m/s: the slowest forward level. Raised with P2-P5 so that avoidance (Tables 4, 7 use P1-P3) keeps enough speed to turn: with tau = 1 s a level is a cruising speed and yaw rate = v tan(delta)/l, so at 0.025 m/s the robot could not get out of a head-on obstacle's way (moving-1 collided); creeping along the protection boundary at P1 is faster too, hence the weaker N levels below (issue 5 tuning: was 0.025)"}
  K_SEEK: {value: 1.0, unit: deg/deg, note: "the beside-obstacle columns MP, MN, HP, HN (issue 10, stall fix; see the tables' comment): steering toward the fault, one degree of wheel angle per degree of fault angle, bounded away from the obstacle. 0.5 and 1.0 gave the same counts on the tuning worlds (seed 1600, 800 worlds): the bounds, not the gain, decide"}
  TC_BLOCKED: {value: 0.08, unit: m, note: "turn_clearance: Blocked up to 8 cm"}
  TC_CLEAR: {value: 0.12, unit: m, note: "turn_clearance: Clear from 12 cm (the 5 cm goal, the servo's 0.3 s to reach the lock and the 2-deg sampling)"}
  N1: {value: -0.010, unit: m/s^2, note: "as navigation.yaml N1 (the same level in every controller) (issue 5 tuning: was -0.050)"}
  P5E: {value: 0.045, unit: m/s^2, note: "E level of P5: half (issue 5 tuning: was 0.0425)"}
  P4E: {value: 0.040, unit: m/s^2, note: "E level of P4: half (issue 5 tuning: was 0.035)"}
  P3E: {value: 0.035, unit: m/s^2, note: "E level of P3: half (issue 5 tuning: was 0.0275)"}
  P2E: {value: 0.030, unit: m/s^2, note: "E level of P2: half (issue 5 tuning: was 0.020)"}
  P1E: {value: 0.025, unit: m/s^2, note: "E level of P1: half (issue 5 tuning: was 0.0125)"}
  N1E: {value: -0.020, unit: m/s^2, note: "E level of N1: twice the braking (issue 5 tuning: was -0.100)"}
  N_GIVE: {value: -0.10, unit: m/s^2, note: "giving way to a moving obstacle (issue 10, sixth round; see the rule give_way: Present): dynamic_avoidance.yaml's NB, the brake of its own 'let it pass'; from 0.04 m/s (static avoidance's usual speed) the robot stops within about 1 cm"}
  # --- breached-level breakpoints (L = d_obs / R_safe, dimensionless; paper Fig. 12
  # gives no numbers; S only when L > 1, i.e. outside the safety boundary) -------------
  B_E: {value: 0.30, unit: "1", note: "E fully true below 0.3: the obstacle is inside 30% of the safety radius"}
  B_PC: {value: 0.68479, unit: "1", note: "E ends / PC fully true from 0.6: the outer part of the safety boundary is 'possible collision'; tuned from 0.6 to 0.68479 (tune diagnostic_robot)"}
  B_SAFE: {value: 1.00, unit: "1", note: "the safety boundary: S is 0 up to L = 1 (paper: S when L > 1), PC fully true up to it"}
  B_S: {value: 1.39044, unit: "1", note: "S fully true from 1.35: avoidance blends in over a 35% band outside the boundary, so the steering is already firm when necessity crosses T_avoid (moving-1 head-on: 0.5 cm clearance with 1.25, 3-6 cm with 1.35-1.5). Was 1.25 (issue 5 tuning: was 1.25); tuned from 1.35 to 1.39044 (tune diagnostic_robot)"}
  # --- d_boundary and delta_theta breakpoints: identical to navigation.yaml -----------
  D_VN: {value: 0.0, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.02)"}
  D_N: {value: 0.10, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.08)"}
  D_M: {value: 0.45, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.20)"}
  D_F: {value: 0.65, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.40)"}
  DT_S: {value: 20.0, unit: deg, note: "as navigation.yaml (issue 5 tuning: was 20.0)"}
  DT_M: {value: 40.0, unit: deg, note: "as navigation.yaml (issue 5 tuning: was 50.0)"}
  DT_L: {value: 65.0, unit: deg, note: "as navigation.yaml (issue 5 tuning: was 90.0)"}

inputs:
  breached:
    unit: "1"
    range: {min: 0, max: 1.5}   # clipped above 1.5, where S is fully true anyway
    terms:
      E:  {shape: left_shoulder, a: B_E, b: B_PC}                   # 1 below 0.3, 0 from 0.6
      PC: {shape: trapezoid, a: B_E, b: B_PC, c: B_SAFE, d: B_S}    # 0.3 / 0.6 / 1.0 / 1.35
      S:  {shape: right_shoulder, a: B_SAFE, b: B_S}                # 0 up to 1.0, 1 from 1.35
  theta_obs:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # The paper's theta_sta_obs: "consistent with the partitioning used for fault point
    # direction", so the same seven sets as navigation.yaml theta_fault (see the comments
    # there: trapezoids, HP owns +-180 exactly, 1-degree crossover with HN on -180..-179).
    terms:
      HN: {shape: trapezoid, a: -180, b: -179, c: -90, d: -60}   # obstacle right side/behind
      MN: {shape: triangle, a: -90, b: -60, c: -30}              # peak -60
      SN: {shape: triangle, a: -60, b: -30, c: 0}                # peak -30
      Z:  {shape: triangle, a: -30, b: 0, c: 30}                 # obstacle dead ahead
      SP: {shape: triangle, a: 0, b: 30, c: 60}                  # peak +30
      MP: {shape: triangle, a: 30, b: 60, c: 90}                 # peak +60
      HP: {shape: trapezoid, a: 60, b: 90, c: 180, d: 181}       # obstacle left side/behind
  d_boundary:
    unit: m
    range: {min: 0, max: 5}
    terms:   # as navigation.yaml
      VN: {shape: left_shoulder, a: D_VN, b: D_N}
      N:  {shape: triangle, a: D_VN, b: D_N, c: D_M}
      M:  {shape: triangle, a: D_N, b: D_M, c: D_F}
      F:  {shape: right_shoulder, a: D_M, b: D_F}
  delta_theta:
    unit: deg
    range: {min: 0, max: 180}
    terms:   # as navigation.yaml
      S: {shape: left_shoulder, a: DT_S, b: DT_M}
      M: {shape: triangle, a: DT_S, b: DT_M, c: DT_L}
      L: {shape: right_shoulder, a: DT_M, b: DT_L}

  turn_clearance:
    unit: m
    range: {min: -0.5, max: 2}
    terms:
      Blocked: {shape: left_shoulder, a: TC_BLOCKED, b: TC_CLEAR}
      Clear: {shape: right_shoulder, a: TC_BLOCKED, b: TC_CLEAR}

  give_way:
    unit: "1"
    description: "1 when a moving obstacle closes on the robot that carrying on would meet and standing still lets by (controller.py, ObstacleAssessment.give_way), else 0"
    range: {min: 0, max: 1}
    terms:
      Absent: {shape: left_shoulder, a: 0, b: 1}    # (not Yes/No: YAML 1.1 tools read those as booleans)
      Present: {shape: right_shoulder, a: 0, b: 1}

signals:
  theta_fault: {unit: deg, description: "fault azimuth, robot frame: the beside-obstacle columns steer toward it (issue 10)"}
  pass_side: {unit: "1"}        # +1 / -1: pass the obstacle on its left / right (see description; issue 10)

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}   # the steering lock
  traction:
    unit: m/s^2
    range: {min: -0.1, max: 0.1}       # N1E .. P5 with headroom

rules:
  # S level (obstacle outside the safety boundary): no steering, traction P5 (paper 4.1.2).
  - if: {breached: S}
    then: {steering: 0}
  - if: {breached: S, give_way: Absent}
    then: {traction: P5}
  # Giving way (issue 10, sixth round; our design, the paper avoids one obstacle at a time):
  # while this file avoids a still obstacle, a walker may be closing on the robot from
  # elsewhere, and static avoidance, which sees only the still obstacle, drove on into its
  # path (on the tuning worlds: walkers passing at 1-3 cm while the robot went round a
  # pillar). give_way is 1 when a moving obstacle closes on the robot, carrying straight on
  # would pass it within switching.course_margin_m and standing still would keep
  # moving_obstacles.dodge_clearance_m (the dodge's own "stand" choice); then the robot
  # brakes (N_GIVE) and steers as before: a still obstacle does not come closer to a robot
  # that stops. Every traction row and table below holds only with give_way Absent, so at 1
  # this rule alone sets the traction and at 0 it changes nothing. The walker's closest
  # approach to a standing robot must fall within the dodge horizon (10 s): a standing
  # prediction cut off before the walker comes by says nothing (mixed-1800-0053 stood for a
  # walker 2.6 m off and was passed at 1.2 cm). Tuning seeds (600 per family): mixed 552 ->
  # 555 (4 cleaner, e.g. tests/data/failure_modes/give_a_*; 1 worse: mixed-1800-0094 stood
  # at its start, 16 cm from a pillar, for an overtaking walker and afterwards passed the
  # pillar at 4.2 cm), navigation, static and moving unchanged, no contact added; without
  # the horizon condition 554. A priority switch instead (dynamic avoidance of the walker,
  # its steering with it; measured without the horizon condition): 554.
  - if: {give_way: Present}
    then: {traction: N_GIVE}

tables:
  # ---- steering ---------------------------------------------------------------------
  # Columns MP, MN, HP, HN: the obstacle is beside the robot (30 deg or more off the
  # heading). Departure from Table 3 (issue 10, the stalls that remained on generated
  # worlds): the paper turns away from such an obstacle (MP -L1, MN +L1) or goes straight
  # (HP, HN 0), whatever the fault's direction. Near the fault the obstacle (a pillar or a
  # walker that stopped there) keeps the necessity High (it lies toward the fault: Table 8's
  # block), the robot stays in avoidance, and turning away from an obstacle beside the
  # fault turned it into the fault's wall at an angle 0.4-1 m off the fault, where
  # equipment protection stops it for good (no reverse gear): on the tuning worlds (seed
  # 1600, 200 per family) most static, moving and mixed failures were such stalls. Now
  # these columns steer toward the fault (K_SEEK * theta_fault, at most L3) but never toward
  # the obstacle's side (allowing HP/HN, the obstacle abeam or behind, up to L1 toward it won
  # 1-4 worlds per family more, but turns the robot's side into an obstacle that overtook it
  # and stopped beside it: failure mode 6's world):
  # - far from equipment (rows F, M) MP and MN keep at least the paper's L1 away from the
  #   obstacle and turn harder when the fault is that way (there, going straight past an
  #   obstacle beside instead of turning away from it met multi-2's cart, which is crossing
  #   behind the pillar: a robot avoiding the pillar does not see the cart, and it stood
  #   3.6 cm from it);
  # - near equipment (rows N, VN) MP and MN may go straight (0) when the fault lies on the
  #   obstacle's side, so that the robot reaches the fault past the obstacle instead of
  #   being turned into the wall.
  # Measured on tuning worlds (seed 1600, 200 per family; clean success, with navigation's
  # L6 at the lock in both): static 182 -> 185, moving 164 -> 167, mixed 145 -> 151,
  # navigation unchanged, no contact added.
  # Rows "turn_clearance: Clear" (issue 10, fifth round): HP and HN steer toward the fault
  # on either side when a full-lock turn toward the obstacle's side keeps 12 cm off it over
  # the next 60 deg of heading (diagnostic_robot.yaml turn_check; preprocessing.py
  # swept_turn_clearance_m). "Never toward the obstacle" held the robot straight beside an
  # obstacle abeam with the fault beyond it, into the wall ahead on its other side, where
  # equipment protection stopped it for good ("boxed": the largest class of stalls left on
  # the tuning worlds). An obstacle abeam and close lies inside the circle the robot's inner
  # side sweeps, and the turn clears it; one farther out meets the robot's side; only the
  # swept footprint tells them apart. Tuning seeds 1600, 1700, 1800 (600 worlds per family),
  # clean success static / moving / mixed: before 567 / 562 / 536; HP/HN toward the fault
  # ungated 557 / 561 / 531 (stalls freed, but many passes at 2-4 cm); gated, looking 180 /
  # 90 / 60 / 45 / 30 deg ahead: mixed 537 / 543 / 545 / 547 / 545, static 570 (569 at 30);
  # Blocked/Clear at 5/8 cm or 10/16 cm: within 2 of 8/12. MP and MN gated the same way:
  # within 2 (not kept: the F/M rows' turn away by L1 stays). No contact added.
  - name: Table 3 (PC level)
    output: steering
    given: {breached: PC}
    columns: {input: theta_obs, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:   # the paper's two rows now have the same cells (one pass_side for both; see description)
      - when: {d_boundary: [F, M], turn_clearance: Blocked}
        cells: {Z: "pass_side * L3", SP: "(L3 - L2) / 2 + pass_side * (L3 + L2) / 2", SN: "(L2 - L3) / 2 + pass_side * (L2 + L3) / 2", MP: "min(-L1, max(-L3, K_SEEK * theta_fault))", MN: "max(L1, min(L3, K_SEEK * theta_fault))", HP: "max(-L3, min(0, K_SEEK * theta_fault))", HN: "max(0, min(L3, K_SEEK * theta_fault))"}
      - when: {d_boundary: [F, M], turn_clearance: Clear}
        cells: {Z: "pass_side * L3", SP: "(L3 - L2) / 2 + pass_side * (L3 + L2) / 2", SN: "(L2 - L3) / 2 + pass_side * (L2 + L3) / 2", MP: "min(-L1, max(-L3, K_SEEK * theta_fault))", MN: "max(L1, min(L3, K_SEEK * theta_fault))", HP: "max(-L3, min(L3, K_SEEK * theta_fault))", HN: "max(-L3, min(L3, K_SEEK * theta_fault))"}
      - when: {d_boundary: [N, VN], turn_clearance: Blocked}
        cells: {Z: "pass_side * L3", SP: "(L3 - L2) / 2 + pass_side * (L3 + L2) / 2", SN: "(L2 - L3) / 2 + pass_side * (L2 + L3) / 2", MP: "max(-L3, min(0, K_SEEK * theta_fault))", MN: "max(0, min(L3, K_SEEK * theta_fault))", HP: "max(-L3, min(0, K_SEEK * theta_fault))", HN: "max(0, min(L3, K_SEEK * theta_fault))"}
      - when: {d_boundary: [N, VN], turn_clearance: Clear}
        cells: {Z: "pass_side * L3", SP: "(L3 - L2) / 2 + pass_side * (L3 + L2) / 2", SN: "(L2 - L3) / 2 + pass_side * (L2 + L3) / 2", MP: "max(-L3, min(0, K_SEEK * theta_fault))", MN: "max(0, min(L3, K_SEEK * theta_fault))", HP: "max(-L3, min(L3, K_SEEK * theta_fault))", HN: "max(-L3, min(L3, K_SEEK * theta_fault))"}

  - name: Table 3 (E level, enhanced)
    output: steering
    given: {breached: E}
    columns: {input: theta_obs, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {d_boundary: [F, M], turn_clearance: Blocked}
        cells: {Z: "pass_side * L3E", SP: "(L3E - L2E) / 2 + pass_side * (L3E + L2E) / 2", SN: "(L2E - L3E) / 2 + pass_side * (L2E + L3E) / 2", MP: "min(-L1E, max(-L3E, K_SEEK * theta_fault))", MN: "max(L1E, min(L3E, K_SEEK * theta_fault))", HP: "max(-L3E, min(0, K_SEEK * theta_fault))", HN: "max(0, min(L3E, K_SEEK * theta_fault))"}
      - when: {d_boundary: [F, M], turn_clearance: Clear}
        cells: {Z: "pass_side * L3E", SP: "(L3E - L2E) / 2 + pass_side * (L3E + L2E) / 2", SN: "(L2E - L3E) / 2 + pass_side * (L2E + L3E) / 2", MP: "min(-L1E, max(-L3E, K_SEEK * theta_fault))", MN: "max(L1E, min(L3E, K_SEEK * theta_fault))", HP: "max(-L3E, min(L3E, K_SEEK * theta_fault))", HN: "max(-L3E, min(L3E, K_SEEK * theta_fault))"}
      - when: {d_boundary: [N, VN], turn_clearance: Blocked}
        cells: {Z: "pass_side * L3E", SP: "(L3E - L2E) / 2 + pass_side * (L3E + L2E) / 2", SN: "(L2E - L3E) / 2 + pass_side * (L2E + L3E) / 2", MP: "max(-L3E, min(0, K_SEEK * theta_fault))", MN: "max(0, min(L3E, K_SEEK * theta_fault))", HP: "max(-L3E, min(0, K_SEEK * theta_fault))", HN: "max(0, min(L3E, K_SEEK * theta_fault))"}
      - when: {d_boundary: [N, VN], turn_clearance: Clear}
        cells: {Z: "pass_side * L3E", SP: "(L3E - L2E) / 2 + pass_side * (L3E + L2E) / 2", SN: "(L2E - L3E) / 2 + pass_side * (L2E + L3E) / 2", MP: "max(-L3E, min(0, K_SEEK * theta_fault))", MN: "max(0, min(L3E, K_SEEK * theta_fault))", HP: "max(-L3E, min(L3E, K_SEEK * theta_fault))", HN: "max(-L3E, min(L3E, K_SEEK * theta_fault))"}

  # ---- traction ---------------------------------------------------------------------
  # The paper's row "VN, S/M" is written as two rows (one per label, same cells) so that
  # the rows' strengths add up exactly to the VN membership (see navigation.yaml).
  - name: Table 4 (PC level)
    output: traction
    given: {breached: PC, give_way: Absent}
    columns: {input: theta_obs, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {d_boundary: [F, M], delta_theta: any}
        cells: {Z: P2, SP: P3, SN: P3, MP: P4, MN: P4, HP: P5, HN: P5}
      - when: {d_boundary: N, delta_theta: any}
        cells: {Z: P1, SP: P2, SN: P2, MP: P3, MN: P3, HP: P4, HN: P4}
      - when: {d_boundary: VN, delta_theta: S}
        cells: {Z: N1, SP: N1, SN: N1, MP: N1, MN: N1, HP: N1, HN: N1}
      - when: {d_boundary: VN, delta_theta: M}
        cells: {Z: N1, SP: N1, SN: N1, MP: N1, MN: N1, HP: N1, HN: N1}
      - when: {d_boundary: VN, delta_theta: L}
        cells: {Z: P1, SP: P2, SN: P2, MP: P3, MN: P3, HP: P4, HN: P4}

  - name: Table 4 (E level, less forward traction, more braking)
    output: traction
    given: {breached: E, give_way: Absent}
    columns: {input: theta_obs, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - when: {d_boundary: [F, M], delta_theta: any}
        cells: {Z: P2E, SP: P3E, SN: P3E, MP: P4E, MN: P4E, HP: P5E, HN: P5E}
      - when: {d_boundary: N, delta_theta: any}
        cells: {Z: P1E, SP: P2E, SN: P2E, MP: P3E, MN: P3E, HP: P4E, HN: P4E}
      - when: {d_boundary: VN, delta_theta: S}
        cells: {Z: N1E, SP: N1E, SN: N1E, MP: N1E, MN: N1E, HP: N1E, HN: N1E}
      - when: {d_boundary: VN, delta_theta: M}
        cells: {Z: N1E, SP: N1E, SN: N1E, MP: N1E, MN: N1E, HP: N1E, HN: N1E}
      - when: {d_boundary: VN, delta_theta: L}
        cells: {Z: P1E, SP: P2E, SN: P2E, MP: P3E, MN: P3E, HP: P4E, HN: P4E}

# Control surfaces for `fuzzy-diag plot surfaces` (Section 4.1.2): steer away from the
# obstacle, less the farther it is off-axis; nothing when Safe; traction lowest for an
# obstacle dead ahead and an Emergency breach.
surfaces:
  - name: Tables 3 and E-level steering over obstacle bearing and breached level (far from equipment, passing on the left)
    output: steering
    x: theta_obs
    y: breached
    fixed: {d_boundary: 1.0, delta_theta: 120.0, pass_side: 1.0, theta_fault: 90.0, turn_clearance: 0.0, give_way: 0.0}
  - name: Table 3 steering over obstacle bearing and boundary distance (passing on the left)
    output: steering
    x: theta_obs
    y: d_boundary
    fixed: {breached: 0.6, delta_theta: 120.0, pass_side: 1.0, theta_fault: 90.0, turn_clearance: 0.0, give_way: 0.0}
  - name: Tables 4 and E-level traction over obstacle bearing and breached level
    output: traction
    x: theta_obs
    y: breached
    fixed: {d_boundary: 1.0, delta_theta: 120.0, pass_side: 1.0, theta_fault: 90.0, turn_clearance: 0.0, give_way: 0.0}
