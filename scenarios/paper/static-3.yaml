schema_version: 1
name: static-3
description: >-
  Static scenario 3 (Fig. 29), positions from the paper: as static-2 with the obstacle at
  (0.5, 2.8) (r 0.2 m, touching the top wall): it barely blocks the way; the paper's
  robot stays in navigation mode throughout and stops by the left wall near the fault.
  Start heading 70 deg (our choice; the paper gives none): facing straight up (90 deg),
  Table 1's suppressed steering ("delta_theta Large") lets the robot meet the protection
  boundary at a shallow angle and creep into the left wall; from 50-75 deg it arrives.
  Expectation (issue 10, a decision): the paper says the necessity "remains low" and
  the robot "maintains navigation mode". With its own Table 8 that cannot hold here for
  our safety radius: every stop within 30 cm of the fault has the pillar inside the E
  level (clearance < 0.3 R_safe_sta = 0.15 m) and in the robot's front half (static trend
  Approach), and E + Approach is at least High (0.67) whatever the block. Measured with
  avoidance switched off (--set hierarchy.switching.avoid_threshold=1.0): the robot
  arrives in navigation (18.7 cm, pillar 13.7 cm), but the necessity is 0.52 at 28 s
  (pillar dead ahead, 0.56 m, block 36 deg) and 0.60-0.67 from 32 s to the stop. The
  paper's narrative fits Table 8 only with a safety radius below about 0.23 m (so that
  13.7 cm is outside the E level, 0.6 R), under half the 0.50 m static-2 needs (its pillar dead ahead must be avoided from ~0.6 m); we keep
  the radius and Table 8 and change the expectation. What the figure shows, and what we
  check: the robot stops by the left wall within 30 cm of the fault, touching nothing,
  and the avoidance it enters turns it LEFT, toward the fault (the pillar touches the
  top wall: nothing to pass on the right). Before issue 10's pass_side the near-wall cell
  (away from the wall: right) and the far cell (toward the fault: left) averaged to no
  turn and the robot drove into the pillar.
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
  expect: {avoids_to: left}   # was never_leaves_navigation: see the description
