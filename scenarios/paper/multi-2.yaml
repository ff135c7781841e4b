schema_version: 1
name: multi-2
description: >-
  Multi-objective scenario 2 (Fig. 36), positions from the paper: as multi-1 with the
  static obstacle at (2.5, 2.0) and the moving one behind it along y = 2.5, right to left,
  starting with the robot. The robot first avoids the static obstacle, then the moving one
  becomes the more urgent. OUR CHOICES: static r 0.2 m; moving r 0.15 m from (4.8, 2.5) at
  0.08 m/s from 0 s for 50 s (it stops at (0.8, 2.5)). The speed is what makes the paper's
  story happen (the paper shows the cart passing the robot at 11.1 cm, so it crossed the
  robot's way after the pillar): with issue 10's controller the robot passes the pillar on
  its left and crosses y = 2.5 near x = 1.8 after ~30 s, where a 0.08 m/s cart meets it
  (22.6 cm, pillar -> cart). Measured with this controller: 0.06 m/s from 0 s passes 1.3 m
  away and is never avoided; 0.06 m/s held until 20-40 s never comes within 1.3 m;
  0.08-0.11 m/s all give pillar -> cart (22-53 cm). Under the previous controller 0.06 m/s
  worked and 0.1 m/s from (4.6, 2.5) never became the priority: the choice depends on the
  controller's path, and the check is the paper's order of avoidance, not a clearance.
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
    motion: {velocity_mps: {x: -0.08, y: 0.0}, start_s: 0, stop_s: 50}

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
