schema_version: 1
name: dynamic_avoidance
description: >-
  Moving-obstacle avoidance, zero-order Takagi-Sugeno. OUR DESIGN (issue 10), replacing
  the paper's Tables 5-7 (Section 4.2.2), with the reasons. The paper steers by the
  obstacle's bearing and the direction of its OWN velocity (theta_obs, theta_obs_v),
  "perpendicular to the obstacle's velocity", and its Table 7 (lost from the source,
  rebuilt here from the principles before issue 10) brakes by the same two inputs. On
  generated worlds nobody tuned for that failed in three ways (issue 10): a robot
  braked to a stop in the path of an obstacle crossing from the side and was hit
  (failure 5), turned toward an obstacle overtaking from behind (failure 6), and kept
  driving into the path of one crossing ahead at twice its speed (21 % obstacle contacts
  on 100 moving-obstacle worlds, seeds 1000-1099). All three come from ignoring the
  robot's own motion: whether a crossing obstacle passes in front or behind depends on
  both velocities. So the one directional input here is theta_dodge (computed in
  scenarios/preprocessing.py, dodge_direction_deg): in the robot's frame the obstacle
  moves along a straight line (v_obs - v_robot); theta_dodge is the direction,
  perpendicular to that line and toward the robot's side of it, in which the robot's
  own motion increases the miss distance fastest. Ahead means keep moving (speed and
  steer toward it: the robot is in front of the obstacle's path); behind means slow down
  and let it pass (the robot is behind the path); beside means turn that way while
  moving. Ties (the robot in the obstacle's path) are settled in preprocessing: away
  from near equipment, else the side that keeps the robot moving, else the fault's
  side, else left (the paper's head-on choice, Section 6.3). The paper's breached level
  (E / PC / S on d_obs / R_safe_dyn, Section 4.2.1) is kept, as are its levels: S ->
  no steering and P5 (NB where the way out is behind: see the S-level table); E -> enhanced steering, and more braking where braking is the
  answer (not less traction everywhere: slowing in front of an obstacle's path holds the
  robot in it). Equipment protection (the paper's Table 6 and its N/VN traction rule) is
  the equipment_protection stage, which caps every mode's traction inside the
  protection boundary, and the dodge's tie-break away from near equipment.
type: takagi_sugeno

operators: {and: product, or: max}
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- steering levels (deg): the same values as static_avoidance.yaml -----------------
  L2: {value: 18.0, unit: deg, note: "firm turn, R = 0.77 m (issue 5 tuning: was 14.0)"}
  L3: {value: 26.0, unit: deg, note: "strong turn, R = 0.51 m, just under the lock: head-on (moving-1) needs every degree, with 20 deg it collided (issue 5 tuning: was 20.0)"}
  L2E: {value: 24.0, unit: deg, note: "E level of L2: 1.33 x L2 (issue 5 tuning: was 19.0)"}
  L3E: {value: 26.5, unit: deg, note: "E level of L3: the steering lock less 0.07 deg (issue 5 tuning: was 26.0)"}
  # --- traction levels (m/s^2; cruise = level * 1 s): same values as navigation.yaml ---
  P6: {value: 0.100, unit: m/s^2, note: "cruise 0.1 m/s = v_max, as navigation.yaml: every way out that keeps the robot moving (issue 10, see the traction tables)"}
  P5: {value: 0.090, unit: m/s^2, note: "cruise 0.09 m/s (issue 5 tuning: was 0.085)"}
  P3: {value: 0.070, unit: m/s^2, note: "cruise 0.07 m/s (issue 5 tuning: was 0.055)"}
  P2: {value: 0.060, unit: m/s^2, note: "cruise 0.06 m/s (issue 5 tuning: was 0.040)"}
  NB: {value: -0.10, unit: m/s^2, note: "let it pass: with theta_dodge behind the robot stands back from the obstacle's path, so braking is safe. Issue 10, fifth round (was -0.05): stopping sooner stops farther from the path; from 0.07 m/s the robot now stops in 0.5 s and 1.7 cm (was 0.9 s and 2.6 cm). On the tuning seeds many head-on walkers passed a robot that had stopped to let them by at 4-5 cm. Sum over seeds 1600-1800 (600 worlds per family) with NB / NBE -0.05 / -0.10, -0.08 / -0.10, -0.10 / -0.10, -0.10 / -0.20: moving 560 / 562 / 562 / 562, mixed 534 / 535 / 536 / 537, obstacle contacts (moving + mixed) 15 / 13 / 13 / 13, static and navigation unchanged (the old Table 7's N1 = -0.01 barely slowed the robot)"}
  NBE: {value: -0.20, unit: m/s^2, note: "E level of NB: twice the braking (the robot's brakes give 2 m/s^2; the output range below allows -0.2, as equipment_protection's). Was -0.10"}
  # --- breached-level breakpoints: identical to static_avoidance.yaml (the paper reuses
  # the static membership functions for the normalised dynamic level) -----------------
  B_E: {value: 0.30, unit: "1", note: "as static_avoidance.yaml"}
  B_PC: {value: 0.60, unit: "1", note: "as static_avoidance.yaml"}
  B_SAFE: {value: 1.00, unit: "1", note: "as static_avoidance.yaml"}
  B_S: {value: 1.35, unit: "1", note: "as static_avoidance.yaml (issue 5 tuning: was 1.25)"}

inputs:
  breached:
    unit: "1"
    range: {min: 0, max: 1.5}
    terms:   # as static_avoidance.yaml
      E:  {shape: left_shoulder, a: B_E, b: B_PC}
      PC: {shape: trapezoid, a: B_E, b: B_PC, c: B_SAFE, d: B_S}
      S:  {shape: right_shoulder, a: B_SAFE, b: B_S}
  theta_dodge:
    unit: deg
    description: "which way the robot should move to pass the obstacle, robot frame (preprocessing.dodge_direction_deg)"
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Eight triangles 45 deg apart, a circular Ruspini partition (the paper's sectors).
    terms:
      F:  {shape: triangle, a: -45, b: 0, c: 45}
      FL: {shape: triangle, a: 0, b: 45, c: 90}
      L:  {shape: triangle, a: 45, b: 90, c: 135}
      BL: {shape: triangle, a: 90, b: 135, c: 180}
      B:  {shape: triangle, a: 135, b: 180, c: 225}
      BR: {shape: triangle, a: -180, b: -135, c: -90}
      R:  {shape: triangle, a: -135, b: -90, c: -45}
      FR: {shape: triangle, a: -90, b: -45, c: 0}

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}
  traction:
    unit: m/s^2
    range: {min: -0.2, max: 0.1}   # NBE .. P6

rules:
  # S level: no steering (paper 4.2.2); its traction P5 is the table "Dodge traction (S
  # level)" below.
  - if: {breached: S}
    then: {steering: 0}

tables:
  # Steering: toward the way out. Straight ahead or behind no turn (speed does it);
  # diagonals a firm turn, sideways the strongest.
  - name: Dodge steering (PC level)
    output: steering
    given: {breached: PC}
    columns: {input: theta_dodge, terms: [F, FL, L, BL, B, BR, R, FR]}
    rows:
      - cells: {F: 0, FL: +L2, L: +L3, BL: +L2, B: 0, BR: -L2, R: -L3, FR: -L2}
  - name: Dodge steering (E level, enhanced)
    output: steering
    given: {breached: E}
    columns: {input: theta_dodge, terms: [F, FL, L, BL, B, BR, R, FR]}
    rows:
      - cells: {F: 0, FL: +L2E, L: +L3E, BL: +L2E, B: 0, BR: -L2E, R: -L3E, FR: -L2E}
  # Traction: keep moving when the way out is ahead or beside (turning needs speed),
  # brake when it is behind (let the obstacle pass in front).
  # Issue 10 (moving-obstacle worlds, seeds 1000-1001): ahead and beside are now P6 (full
  # speed, 0.1 m/s), were F P5, FL/FR P3, L/R P2 (0.09, 0.07, 0.06 m/s). Why: theta_dodge
  # says "carry on" when the obstacle's path relative to the robot moving at v_max (0.1 m/s)
  # keeps 0.10 m (preprocessing.dodge_direction_deg); at 0.06-0.09 m/s the robot stayed in
  # that path longer than predicted and obstacles coming from behind-beside caught it
  # (moving-1000-0041 head-on, moving-1001-0061 head-on, moving-1001-0024 crossing: contacts).
  # The lateral distance gained while turning toward a way out beside grows with speed,
  # the turn radius does not depend on it; equipment protection still caps the traction
  # inside the protection boundary.
  # S level (issue 10, fifth round; departs from the paper's P5 for every S case): P5
  # where the way out is ahead or beside, NB where it is behind. The robot is in dynamic
  # avoidance only when the necessity says the obstacle matters (a collision course), so
  # outside the safety boundary too "let it pass" means stop: with P5 the S level's weight
  # (breached 1.0-1.35) outvoted the PC level's brake, and a robot that had decided to stand
  # at L = 1.2 drove on for 2.5 s toward the obstacle's path (moving-1700-0097: the walker
  # passed it at 1.0 cm). Tuning seeds (600 per family), clean success moving / mixed 565 /
  # 544 -> 566 / 545, obstacle contacts moving 5 -> 3 (mixed 6 -> 6); braking at 0 / -0.05
  # / -0.2: within 1 of these, contacts 5 / 4 / 3. Per world it reshuffles: 4 runs cleaner,
  # 1 (moving-1800-0113) stood for a walker the carry-on prediction cleared by 9.2 cm
  # (under the 10 cm asked) and was passed at 0.7 cm.
  - name: Dodge traction (S level)
    output: traction
    given: {breached: S}
    columns: {input: theta_dodge, terms: [F, FL, L, BL, B, BR, R, FR]}
    rows:
      - cells: {F: P5, FL: P5, L: P5, BL: NB, B: NB, BR: NB, R: P5, FR: P5}
  - name: Dodge traction (PC level)
    output: traction
    given: {breached: PC}
    columns: {input: theta_dodge, terms: [F, FL, L, BL, B, BR, R, FR]}
    rows:
      - cells: {F: P6, FL: P6, L: P6, BL: NB, B: NB, BR: NB, R: P6, FR: P6}
  - name: Dodge traction (E level, harder braking, never less forward speed)
    output: traction
    given: {breached: E}
    columns: {input: theta_dodge, terms: [F, FL, L, BL, B, BR, R, FR]}
    rows:
      - cells: {F: P6, FL: P6, L: P6, BL: NBE, B: NBE, BR: NBE, R: P6, FR: P6}

surfaces:
  - name: Dodge steering over the way out and the breached level
    output: steering
    x: theta_dodge
    y: breached
    fixed: {}
  - name: Dodge traction over the way out and the breached level
    output: traction
    x: theta_dodge
    y: breached
    fixed: {}
