schema_version: 1
name: necessity
description: >-
  Obstacle-avoidance necessity (paper Section 5.1, Table 8), Mamdani: min AND, max OR
  over the labels of one input, min implication, max aggregation, centroid. Evaluated for
  the priority obstacle (see urgency.yaml); avoidance mode when necessity >= T_avoid = 0.5
  (diagnostic_robot.yaml). Inputs: breached = d_obs / R_safe (static or dynamic),
  trend = wrap(theta_rel_v - theta_obs) for a moving obstacle, wrap(180 - theta_obs) for a
  static one (docs/controller-contract.md: an obstacle moving straight at the robot has
  trend +-180), block = wrap(theta_fault - theta_obs). The output sets' shapes (the
  paper's Fig. 22, which says "seven" sets and lists four) are our choice: a Ruspini
  partition of triangles on [0, 1] with peaks 0, 1/3, 2/3, 1, so the single-set
  centroids are 0.111, 0.333, 0.667, 0.889 and T_avoid = 0.5 sits exactly between Med
  and High (the paper: "the semantic median partition point"): Low and Med never trigger
  avoidance on their own, High and VeryHigh do.
type: mamdani

operators: {and: min, or: max, implication: min, aggregation: max}
# The input partitions are complete, so a rule always fires; if none did, report "no
# need to avoid".
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  # --- breached-level breakpoints: identical to static_avoidance.yaml ------------------
  B_E: {value: 0.30, unit: "1", note: "as static_avoidance.yaml"}
  B_PC: {value: 0.60, unit: "1", note: "as static_avoidance.yaml"}
  B_SAFE: {value: 1.00, unit: "1", note: "as static_avoidance.yaml"}
  B_S: {value: 1.35, unit: "1", note: "as static_avoidance.yaml (issue 5 tuning: was 1.25)"}
  # --- output set peaks on [0, 1] ------------------------------------------------------
  NEC_MED: {value: 0.3333, unit: "1", note: "Med peak: a third of the way up; Med alone defuzzifies to 1/3 < T_avoid"}
  NEC_HIGH: {value: 0.6667, unit: "1", note: "High peak: two thirds; High alone defuzzifies to 2/3 > T_avoid"}

inputs:
  breached:
    unit: "1"
    range: {min: 0, max: 1.5}   # the paper's x2 range; clipped above, where S = 1
    terms:   # as static_avoidance.yaml
      E:  {shape: left_shoulder, a: B_E, b: B_PC}
      PC: {shape: trapezoid, a: B_E, b: B_PC, c: B_SAFE, d: B_S}
      S:  {shape: right_shoulder, a: B_SAFE, b: B_S}
  trend:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Approach centred on +-180 (moving at the robot), Recede on 0 (moving straight
    # away); complementary trapezoids crossing at +-90 (tangential motion is half of
    # each). Fully Approach within 45 deg of head-on (closing speed >= 0.71 of the
    # relative speed), fully Recede within 45 deg of straight away. No shoulders on a
    # circular input (their shifted copies would cover the whole circle).
    terms:
      Recede:   {shape: trapezoid, a: -135, b: -45, c: 45, d: 135}   # 1 on |trend| <= 45, 0 from |trend| >= 135
      Approach: {shape: trapezoid, a: 45, b: 135, c: 225, d: 315}    # 1 on |trend| >= 135 (wraps through +-180), 0 on |trend| <= 45
  block:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    # Block when the obstacle lies near the fault direction; Block and NoBlock cross at
    # |block| = 45 deg (paper Section 5.1). Block is fully true within +-15 deg: a 0.2 m
    # obstacle 1 m away subtends about +-11 deg, plus a margin for the robot's 0.19 m
    # width. Fully NoBlock beyond 75 deg.
    terms:
      Block:   {shape: trapezoid, a: -75, b: -15, c: 15, d: 75}      # 0.5 at +-45
      NoBlock: {shape: trapezoid, a: 15, b: 75, c: 285, d: 345}      # = 1 - Block around the circle (285..345 is -75..-15)

outputs:
  necessity:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      Low:      {shape: triangle, a: 0, b: 0, c: NEC_MED}
      Med:      {shape: triangle, a: 0, b: NEC_MED, c: NEC_HIGH}
      High:     {shape: triangle, a: NEC_MED, b: NEC_HIGH, c: 1}
      VeryHigh: {shape: triangle, a: NEC_HIGH, b: 1, c: 1}
    defuzzifier: {method: centroid, resolution: 1001}

rules:
  - if: {breached: S}          # outside the safety boundary: whatever the trend and block
    then: {necessity: Low}

tables:
  - name: Table 8
    output: necessity
    columns: {input: block, terms: [Block, NoBlock]}
    rows:
      - when: {breached: PC, trend: Approach}
        cells: {Block: High, NoBlock: Med}
      - when: {breached: PC, trend: Recede}
        cells: {Block: Med, NoBlock: Low}
      - when: {breached: E, trend: Approach}
        cells: {Block: VeryHigh, NoBlock: High}
      - when: {breached: E, trend: Recede}
        cells: {Block: Med, NoBlock: Low}

# Control surfaces for `fuzzy-diag plot surfaces` (Table 8): necessity over breached
# level and block angle, for an approaching and for a receding obstacle.
surfaces:
  - name: necessity over breached level and block angle, approaching
    output: necessity
    x: block
    y: breached
    fixed: {trend: 180.0}
  - name: necessity over breached level and block angle, receding
    output: necessity
    x: block
    y: breached
    fixed: {trend: 0.0}
