schema_version: 1
name: multi-2
description: >-
  Multi-objective scenario 2 (Fig. 36), positions from the paper: as multi-1 with the
  static obstacle at (2.5, 2.0) and the moving one behind it along y = 2.5, right to left,
  starting with the robot. The robot first avoids the static obstacle, then the moving one
  becomes the more urgent. OUR CHOICES: static r 0.2 m; moving r 0.15 m from (4.8, 2.5) at
  0.06 m/s, standing until 30 s and then moving for 70 s (it stops at (0.6, 2.5)). The
  start time is what makes the paper's story happen: the paper shows the cart passing the
  robot at 11.1 cm, i.e. it crosses the robot's way after the pillar; moving from 0 s it
  passed the robot's line ~25 s before the robot got there (46 cm away, never avoided),
  and from 30 s it meets the robot just after static avoidance ends (~31 s). Measured
  (issue 10 controller): start 20-33 s all give pillar -> cart with 5-39 cm to the cart;
  start 36 s ends in contact (the robot stops with its nose in the cart's lane) - a
  controller failure kept as tests/data/failure_modes/ material, not hidden by this choice.
  At 0.1 m/s from (4.6, 2.5) the moving obstacle never became the priority.
seed: 1

world:
  width_m: 5.0
  height_m: 5.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 4.0, y: 5.0}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 2.0, y: 0.0, heading_deg: 90}

obstacles:
  pillar: {radius_m: 0.2, position: {x: 2.5, y: 2.0}}
  cart:
    radius_m: 0.15
    position: {x: 4.8, y: 2.5}
    motion: {velocity_mps: {x: -0.06, y: 0.0}, start_s: 30, stop_s: 100}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 150
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.4, Figure 36 (multi-objective scenario 2)
  min_obstacle_clearance_m: {pillar: 0.065, cart: 0.111}
  min_equipment_clearance_m: 0.097
  final_fault_distance_m: 0.118
  expect: {priority_sequence: [pillar, cart]}
