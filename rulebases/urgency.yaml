schema_version: 1
name: urgency
description: >-
  Obstacle urgency (paper Section 5.2, Table 9), Mamdani with the same operators and
  centroid as necessity.yaml. Evaluated for every obstacle; the one with the highest
  urgency is the priority obstacle. Inputs breached and trend are defined and
  partitioned exactly as in necessity.yaml. Output sets (paper Fig. 24, no numbers): a
  Ruspini partition of triangles on [0, 1] with peaks 0, 0.5, 1 (single-set centroids
  1/6, 1/2, 5/6); only the ranking between obstacles matters here, so the shapes just
  need to be ordered and evenly spread.
type: mamdani

operators: {and: min, or: max, implication: min, aggregation: max}
on_no_rule_fired: {action: default, value: 0.0}
on_out_of_range: clip

constants:
  B_E: {value: 0.30, unit: "1", note: "as static_avoidance.yaml"}
  B_PC: {value: 0.60, unit: "1", note: "as static_avoidance.yaml"}
  B_SAFE: {value: 1.00, unit: "1", note: "as static_avoidance.yaml"}
  B_S: {value: 1.35, unit: "1", note: "as static_avoidance.yaml (issue 5 tuning: was 1.25)"}
  URG_MED: {value: 0.5, unit: "1", note: "Med peak in the middle of [0, 1]"}

inputs:
  breached:
    unit: "1"
    range: {min: 0, max: 1.5}
    terms:   # as static_avoidance.yaml
      E:  {shape: left_shoulder, a: B_E, b: B_PC}
      PC: {shape: trapezoid, a: B_E, b: B_PC, c: B_SAFE, d: B_S}
      S:  {shape: right_shoulder, a: B_SAFE, b: B_S}
  trend:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:   # as necessity.yaml
      Recede:   {shape: trapezoid, a: -135, b: -45, c: 45, d: 135}
      Approach: {shape: trapezoid, a: 45, b: 135, c: 225, d: 315}

outputs:
  urgency:
    unit: "1"
    range: {min: 0, max: 1}
    terms:
      Low:  {shape: triangle, a: 0, b: 0, c: URG_MED}
      Med:  {shape: triangle, a: 0, b: URG_MED, c: 1}
      High: {shape: triangle, a: URG_MED, b: 1, c: 1}
    defuzzifier: {method: centroid, resolution: 1001}

rules:
  - if: {breached: S}
    then: {urgency: Low}

tables:
  - name: Table 9
    output: urgency
    columns: {input: trend, terms: [Approach, Recede]}
    rows:
      - when: {breached: PC}
        cells: {Approach: Med, Recede: Low}
      - when: {breached: E}
        cells: {Approach: High, Recede: Med}

# Control surface for `fuzzy-diag plot surfaces` (Table 9).
surfaces:
  - name: urgency over breached level and trend angle
    output: urgency
    x: trend
    y: breached
