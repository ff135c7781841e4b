schema_version: 1
name: static-3
description: >-
  Static scenario 3 (Fig. 29), positions from the paper: as static-2 with the obstacle at
  (0.5, 2.8) (r 0.2 m, touching the top wall): it barely blocks the way, so the robot
  should stay in navigation mode throughout and stop by the left wall near the fault.
  Start heading 70 deg (our choice; the paper gives none): facing straight up (90 deg),
  Table 1's suppressed steering ("delta_theta Large") lets the robot meet the protection
  boundary at a shallow angle and creep into the left wall; from 50-75 deg it arrives.
  Known miss: the robot still enters static avoidance near the fault. Any stop within
  30 cm of the fault lies inside the circle through fault and pillar where the block
  angle exceeds 45 deg, at a breached level below Safe, so Table 8 gives necessity
  0.52-0.56 > T_avoid; no value-only tuning found that keeps static-2 (which needs
  avoidance from ~0.6 m) and static-3 both right (README, "Reproducing the paper").
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 0.0, y: 2.5}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 0.5, y: 0.0, heading_deg: 70}   # our choice, see description

obstacles:
  pillar: {radius_m: 0.2, position: {x: 0.5, y: 2.8}}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.2, Figure 29 (static scenario 3)
  min_equipment_clearance_m: 0.076
  final_fault_distance_m: 0.256
  expect: {never_leaves_navigation: true}
