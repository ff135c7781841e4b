schema_version: 1
name: dynamic_avoidance
description: >-
  Moving-obstacle avoidance (paper Section 4.2), zero-order Takagi-Sugeno.
  steering: S level -> 0; PC level -> Table 5 (d_boundary F or M) and Table 6
  (d_boundary N or VN, equipment protection); E level -> the same tables with the
  enhanced levels L1E-L3E. traction: S level -> P5; PC level -> Table 7 (F or M) and P2
  (N or VN); E level -> Table 7 with P1E-P3E and N1E, and P1 (N or VN).
  TABLE 7 IS OUR DESIGN: the source prints Table 5 again under Table 7's title, so the
  traction table below is built from the principles of Section 4.2.2 (2); the legend
  above it says which principle each cell follows. Inputs: breached = d_obs /
  R_safe_dyn, theta_obs = bearing of the obstacle (the paper's theta_dyn_obs),
  theta_obs_v = direction of the obstacle's own velocity in the robot frame, both in the
  eight 45-degree sectors F FL L BL B BR R FR (the paper says "seven" and lists eight);
  d_boundary as in navigation.yaml. Signals theta_fault and theta_boundary only set
  signs. Table 5's sgn(theta_fault) * L3 cells (obstacle F or B, moving F or B) are
  written rotation-invariantly, as in static_avoidance.yaml, so that a head-on obstacle
  with the fault behind it (the paper's dyn-1) does not make the steering flip sign as the
  robot turns: obstacle F -> side(theta_fault - theta_obs); obstacle B -> the same with
  the obstacle's bearing mirrored through the robot (theta_obs - 180 * side(theta_obs),
  i.e. the direction it comes from, seen ahead). At the sector centres (0 and 180) both
  are exactly the paper's sgn(theta_fault). side(x) is sgn(x) with 0 read as +1, so ties
  turn LEFT (paper 6.3); side(-theta_boundary) is -sgn(theta_boundary), ties left.
type: takagi_sugeno

operators: {and: product, or: max}
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- steering levels (deg): the same values as static_avoidance.yaml -----------------
  L1: {value: 10.0, unit: deg, note: "mild turn, R = 1.42 m (issue 5 tuning: was 8.0)"}
  L2: {value: 18.0, unit: deg, note: "firm turn, R = 0.77 m (issue 5 tuning: was 14.0)"}
  L3: {value: 26.0, unit: deg, note: "strong turn, R = 0.51 m, just under the lock: head-on (moving-1) needs every degree, with 20 deg it collided (issue 5 tuning: was 20.0)"}
  L1E: {value: 14.0, unit: deg, note: "E level of L1: 1.4 x L1 (issue 5 tuning: was 11.0)"}
  L2E: {value: 24.0, unit: deg, note: "E level of L2: 1.33 x L2 (issue 5 tuning: was 19.0)"}
  L3E: {value: 26.5, unit: deg, note: "E level of L3: the steering lock less 0.07 deg (issue 5 tuning: was 26.0)"}
  # --- traction levels (m/s^2; cruise = level * 1 s): same values as navigation.yaml ---
  P5: {value: 0.090, unit: m/s^2, note: "cruise 0.09 m/s (issue 5 tuning: was 0.085)"}
  P3: {value: 0.070, unit: m/s^2, note: "cruise 0.07 m/s (issue 5 tuning: was 0.055)"}
  P2: {value: 0.060, unit: m/s^2, note: "cruise 0.06 m/s (issue 5 tuning: was 0.040)"}
  P1: {value: 0.050, unit: m/s^2, note: "cruise 0.05 m/s: the slowest forward level. Raised with P2-P5 so that avoidance (Tables 4, 7 use P1-P3) keeps enough speed to turn: with tau = 1 s a level is a cruising speed and yaw rate = v tan(delta)/l, so at 0.025 m/s the robot could not get out of a head-on obstacle's way (moving-1 collided); creeping along the protection boundary at P1 is faster too, hence the weaker N levels below (issue 5 tuning: was 0.025)"}
  N1: {value: -0.010, unit: m/s^2, note: "as navigation.yaml N1: light 'let it pass' braking; with -0.05 the robot stopped in the path of an obstacle crossing from the front-left and was hit (moving-2) (issue 5 tuning: was -0.050)"}
  P3E: {value: 0.065, unit: m/s^2, note: "E level of P3, just under it: an emergency must not make the robot crawl (yaw rate = v tan(delta)/l), the moving-1 collision (issue 5 tuning: was 0.0275)"}
  P2E: {value: 0.055, unit: m/s^2, note: "E level of P2, just under it (see P3E) (issue 5 tuning: was 0.020)"}
  P1E: {value: 0.045, unit: m/s^2, note: "E level of P1, just under it (see P3E) (issue 5 tuning: was 0.0125)"}
  N1E: {value: -0.020, unit: m/s^2, note: "E level of N1: twice the braking (issue 5 tuning: was -0.100)"}
  # --- breached-level breakpoints: identical to static_avoidance.yaml (the paper reuses
  # the static membership functions for the normalised dynamic level) -----------------
  B_E: {value: 0.30, unit: "1", note: "as static_avoidance.yaml"}
  B_PC: {value: 0.60, unit: "1", note: "as static_avoidance.yaml"}
  B_SAFE: {value: 1.00, unit: "1", note: "as static_avoidance.yaml"}
  B_S: {value: 1.35, unit: "1", note: "as static_avoidance.yaml (issue 5 tuning: was 1.25)"}
  # --- d_boundary breakpoints: identical to navigation.yaml -----------------------------
  D_VN: {value: 0.0, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.02)"}
  D_N: {value: 0.10, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.08)"}
  D_M: {value: 0.45, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.20)"}
  D_F: {value: 0.65, unit: m, note: "as navigation.yaml (issue 5 tuning: was 0.40)"}

inputs:
  breached:
    unit: "1"
    range: {min: 0, max: 1.5}
    terms:   # as static_avoidance.yaml
      E:  {shape: left_shoulder, a: B_E, b: B_PC}
      PC: {shape: trapezoid, a: B_E, b: B_PC, c: B_SAFE, d: B_S}
      S:  {shape: right_shoulder, a: B_SAFE, b: B_S}
  theta_obs:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Eight triangles 45 deg apart (paper Figs. 15, 16), a circular Ruspini partition:
    # each sector's centre has membership 1 in it and 0 in every other sector. B is
    # written around +180 and reaches past it; on the circular input it covers -180..-135.
    terms:
      F:  {shape: triangle, a: -45, b: 0, c: 45}
      FL: {shape: triangle, a: 0, b: 45, c: 90}
      L:  {shape: triangle, a: 45, b: 90, c: 135}
      BL: {shape: triangle, a: 90, b: 135, c: 180}
      B:  {shape: triangle, a: 135, b: 180, c: 225}
      BR: {shape: triangle, a: -180, b: -135, c: -90}
      R:  {shape: triangle, a: -135, b: -90, c: -45}
      FR: {shape: triangle, a: -90, b: -45, c: 0}
  theta_obs_v:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:   # the same eight sectors (paper Fig. 17)
      F:  {shape: triangle, a: -45, b: 0, c: 45}
      FL: {shape: triangle, a: 0, b: 45, c: 90}
      L:  {shape: triangle, a: 45, b: 90, c: 135}
      BL: {shape: triangle, a: 90, b: 135, c: 180}
      B:  {shape: triangle, a: 135, b: 180, c: 225}
      BR: {shape: triangle, a: -180, b: -135, c: -90}
      R:  {shape: triangle, a: -135, b: -90, c: -45}
      FR: {shape: triangle, a: -90, b: -45, c: 0}
  d_boundary:
    unit: m
    range: {min: 0, max: 5}
    terms:   # as navigation.yaml
      VN: {shape: left_shoulder, a: D_VN, b: D_N}
      N:  {shape: triangle, a: D_VN, b: D_N, c: D_M}
      M:  {shape: triangle, a: D_N, b: D_M, c: D_F}
      F:  {shape: right_shoulder, a: D_M, b: D_F}

signals:
  theta_fault: {unit: deg}
  theta_boundary: {unit: deg}

outputs:
  steering:
    unit: deg
    range: {min: -26.57, max: 26.57}
  traction:
    unit: m/s^2
    range: {min: -0.1, max: 0.1}

rules:
  # S level: no steering, traction P5 (paper 4.2.2).
  - if: {breached: S}
    then: {steering: 0, traction: P5}
  # Equipment protection traction (paper 4.2.2 (2), last paragraph): d_boundary N or VN
  # -> P2 at PC level, P1 at E level, whatever the obstacle does.
  - if: {breached: PC, d_boundary: [N, VN]}
    then: {traction: P2}
  - if: {breached: E, d_boundary: [N, VN]}
    then: {traction: P1}

tables:
  # ---- steering, PC level ------------------------------------------------------------
  - name: Table 5 (PC level)
    output: steering
    given: {breached: PC, d_boundary: [F, M]}
    columns: {input: theta_obs_v, terms: [F, B, FL, L, BL, FR, R, BR]}
    rows:
      - when: {theta_obs: F}       # the paper's row "F, B", split only to give each its rotation-invariant sign
        cells: {F: "side(theta_fault - theta_obs) * L3", B: "side(theta_fault - theta_obs) * L3", FL: -L3, L: 0, BL: +L3, FR: +L3, R: 0, BR: -L3}
      - when: {theta_obs: B}
        cells: {F: "side(theta_fault - (theta_obs - 180 * side(theta_obs))) * L3", B: "side(theta_fault - (theta_obs - 180 * side(theta_obs))) * L3", FL: -L3, L: 0, BL: +L3, FR: +L3, R: 0, BR: -L3}
      - when: {theta_obs: FL}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L2, R: 0, BR: -L2}
      - when: {theta_obs: BL}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L2, R: 0, BR: 0}
      - when: {theta_obs: L}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L1, R: 0, BR: 0}
      - when: {theta_obs: FR}
        cells: {F: 0, B: 0, FL: -L2, L: 0, BL: +L2, FR: 0, R: 0, BR: 0}
      - when: {theta_obs: BR}
        cells: {F: 0, B: 0, FL: -L2, L: 0, BL: 0, FR: 0, R: 0, BR: 0}
      - when: {theta_obs: R}
        cells: {F: 0, B: 0, FL: -L1, L: 0, BL: 0, FR: 0, R: 0, BR: 0}

  - name: Table 6 (PC level, equipment protection)
    output: steering
    given: {breached: PC, d_boundary: [N, VN]}
    columns: {input: theta_obs_v, terms: [F, B, FL, BL, FR, BR, L, R]}
    rows:
      - when: {theta_obs: any}
        cells:
          F: "side(-theta_boundary) * L1"
          B: "side(-theta_boundary) * L1"
          FL: "side(-theta_boundary) * L2"
          BL: "side(-theta_boundary) * L2"
          FR: "side(-theta_boundary) * L2"
          BR: "side(-theta_boundary) * L2"
          L: "side(-theta_boundary) * L3"
          R: "side(-theta_boundary) * L3"

  # ---- steering, E level (enhanced) ----------------------------------------------------
  - name: Table 5 (E level, enhanced)
    output: steering
    given: {breached: E, d_boundary: [F, M]}
    columns: {input: theta_obs_v, terms: [F, B, FL, L, BL, FR, R, BR]}
    rows:
      - when: {theta_obs: F}       # the paper's row "F, B", split only to give each its rotation-invariant sign
        cells: {F: "side(theta_fault - theta_obs) * L3E", B: "side(theta_fault - theta_obs) * L3E", FL: -L3E, L: 0, BL: +L3E, FR: +L3E, R: 0, BR: -L3E}
      - when: {theta_obs: B}
        cells: {F: "side(theta_fault - (theta_obs - 180 * side(theta_obs))) * L3E", B: "side(theta_fault - (theta_obs - 180 * side(theta_obs))) * L3E", FL: -L3E, L: 0, BL: +L3E, FR: +L3E, R: 0, BR: -L3E}
      - when: {theta_obs: FL}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L2E, R: 0, BR: -L2E}
      - when: {theta_obs: BL}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L2E, R: 0, BR: 0}
      - when: {theta_obs: L}
        cells: {F: 0, B: 0, FL: 0, L: 0, BL: 0, FR: +L1E, R: 0, BR: 0}
      - when: {theta_obs: FR}
        cells: {F: 0, B: 0, FL: -L2E, L: 0, BL: +L2E, FR: 0, R: 0, BR: 0}
      - when: {theta_obs: BR}
        cells: {F: 0, B: 0, FL: -L2E, L: 0, BL: 0, FR: 0, R: 0, BR: 0}
      - when: {theta_obs: R}
        cells: {F: 0, B: 0, FL: -L1E, L: 0, BL: 0, FR: 0, R: 0, BR: 0}

  - name: Table 6 (E level, equipment protection, enhanced)
    output: steering
    given: {breached: E, d_boundary: [N, VN]}
    columns: {input: theta_obs_v, terms: [F, B, FL, BL, FR, BR, L, R]}
    rows:
      - when: {theta_obs: any}
        cells:
          F: "side(-theta_boundary) * L1E"
          B: "side(-theta_boundary) * L1E"
          FL: "side(-theta_boundary) * L2E"
          BL: "side(-theta_boundary) * L2E"
          FR: "side(-theta_boundary) * L2E"
          BR: "side(-theta_boundary) * L2E"
          L: "side(-theta_boundary) * L3E"
          R: "side(-theta_boundary) * L3E"

  # ---- traction: Table 7 (designed here; the source lost it) -----------------------------
  # Principles (paper Section 4.2.2 (2)), numbered as used in the cell legend:
  #   1  motion toward the robot's FRONT -> moderate reduction: P2. Used for an obstacle
  #      closing obliquely (|wrap(theta_obs_v - theta_obs)| = 135) whose path meets the
  #      robot's axis ahead of it or which is on/parallel to the axis, and for a
  #      tangential one (difference 90) whose path crosses the axis ahead of the robot.
  #   2  motion straight TOWARD the robot (difference 180) -> significant reduction: P1.
  #   3  moving AWAY (difference <= 45) -> normal traction: P3.
  #   3b (our reading, where the paper is silent) passing clear: tangential and not
  #      crossing ahead, or closing but crossing the axis BEHIND the robot -> normal
  #      traction P3 (braking would hold the robot in the obstacle's path).
  #   4  velocity direction extreme left or right (L, R) -> braking N1, applied when the
  #      obstacle is ahead of or abeam the robot (rows F FL FR L R) and moves toward or
  #      across its axis. Not applied (P3) where the lateral motion carries it away
  #      (e.g. FL moving L, L moving L: principle 3 wins) or crosses behind (rows B BL
  #      BR: braking cannot help): our reading of where the principle is meant to act.
  #   5  E level: the same cells with P1E/P2E/P3E (less forward) and N1E (more braking).
  #   6  d_boundary N or VN: P2 at PC, P1 at E (the rules above), so this table is given
  #      d_boundary F or M.
  # The table is mirror-symmetric (FL<->FR, L<->R, BL<->BR in rows and columns).
  # Checks against the paper's scenarios: dyn-2 (front-left, moving BR): P1 and a right
  # turn; dyn-3 (crossing from front-left, moving R): N1 "braking applied"; dyn-5 (rear-
  # left moving FR): P1 with a left turn ("a left turn combined with braking").
  - name: Table 7 (PC level, designed)
    output: traction
    given: {breached: PC, d_boundary: [F, M]}
    columns: {input: theta_obs_v, terms: [F, B, FL, L, BL, FR, R, BR]}
    rows:
      - when: {theta_obs: F}       # principle  F:3  B:2  FL:3  L:4   BL:1  FR:3  R:4   BR:1
        cells: {F: P3, B: P1, FL: P3, L: N1, BL: P2, FR: P3, R: N1, BR: P2}
      - when: {theta_obs: B}       # principle  F:2  B:3  FL:1  L:3b  BL:3  FR:1  R:3b  BR:3
        cells: {F: P1, B: P3, FL: P2, L: P3, BL: P3, FR: P2, R: P3, BR: P3}
      - when: {theta_obs: FL}      # principle  F:3  B:1  FL:3  L:3   BL:3b FR:1  R:4   BR:2
        cells: {F: P3, B: P2, FL: P3, L: P3, BL: P3, FR: P2, R: N1, BR: P1}
      - when: {theta_obs: BL}      # principle  F:1  B:3  FL:3b L:3   BL:3  FR:2  R:3b  BR:3b
        cells: {F: P2, B: P3, FL: P3, L: P3, BL: P3, FR: P1, R: P3, BR: P3}
      - when: {theta_obs: L}       # principle  F:3b B:3b FL:3  L:3   BL:3  FR:1  R:4   BR:3b
        cells: {F: P3, B: P3, FL: P3, L: P3, BL: P3, FR: P2, R: N1, BR: P3}
      - when: {theta_obs: FR}      # principle  F:3  B:1  FL:1  L:4   BL:2  FR:3  R:3   BR:3b
        cells: {F: P3, B: P2, FL: P2, L: N1, BL: P1, FR: P3, R: P3, BR: P3}
      - when: {theta_obs: BR}      # principle  F:1  B:3  FL:2  L:3b  BL:3b FR:3b R:3   BR:3
        cells: {F: P2, B: P3, FL: P1, L: P3, BL: P3, FR: P3, R: P3, BR: P3}
      - when: {theta_obs: R}       # principle  F:3b B:3b FL:1  L:4   BL:3b FR:3  R:3   BR:3
        cells: {F: P3, B: P3, FL: P2, L: N1, BL: P3, FR: P3, R: P3, BR: P3}

  - name: Table 7 (E level, designed; principle 5)
    output: traction
    given: {breached: E, d_boundary: [F, M]}
    columns: {input: theta_obs_v, terms: [F, B, FL, L, BL, FR, R, BR]}
    rows:
      - when: {theta_obs: F}
        cells: {F: P3E, B: P1E, FL: P3E, L: N1E, BL: P2E, FR: P3E, R: N1E, BR: P2E}
      - when: {theta_obs: B}
        cells: {F: P1E, B: P3E, FL: P2E, L: P3E, BL: P3E, FR: P2E, R: P3E, BR: P3E}
      - when: {theta_obs: FL}
        cells: {F: P3E, B: P2E, FL: P3E, L: P3E, BL: P3E, FR: P2E, R: N1E, BR: P1E}
      - when: {theta_obs: BL}
        cells: {F: P2E, B: P3E, FL: P3E, L: P3E, BL: P3E, FR: P1E, R: P3E, BR: P3E}
      - when: {theta_obs: L}
        cells: {F: P3E, B: P3E, FL: P3E, L: P3E, BL: P3E, FR: P2E, R: N1E, BR: P3E}
      - when: {theta_obs: FR}
        cells: {F: P3E, B: P2E, FL: P2E, L: N1E, BL: P1E, FR: P3E, R: P3E, BR: P3E}
      - when: {theta_obs: BR}
        cells: {F: P2E, B: P3E, FL: P1E, L: P3E, BL: P3E, FR: P3E, R: P3E, BR: P3E}
      - when: {theta_obs: R}
        cells: {F: P3E, B: P3E, FL: P2E, L: N1E, BL: P3E, FR: P3E, R: P3E, BR: P3E}

# Control surfaces for `fuzzy-diag plot surfaces` (Section 4.2.2): steering
# perpendicular to the obstacle's velocity, traction cut for obstacles moving at the robot.
surfaces:
  - name: Table 5 steering over obstacle bearing and velocity direction
    output: steering
    x: theta_obs
    y: theta_obs_v
    fixed: {breached: 0.6, d_boundary: 1.0, theta_fault: 10.0, theta_boundary: 90.0}
  - name: Table 7 traction over obstacle bearing and velocity direction
    output: traction
    x: theta_obs
    y: theta_obs_v
    fixed: {breached: 0.6, d_boundary: 1.0, theta_fault: 10.0, theta_boundary: 90.0}
  - name: Table 6 steering near equipment over velocity direction and boundary distance
    output: steering
    x: theta_obs_v
    y: d_boundary
    fixed: {breached: 0.6, theta_obs: 0.0, theta_fault: 10.0, theta_boundary: 90.0}
