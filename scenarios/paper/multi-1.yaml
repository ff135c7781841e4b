schema_version: 1
name: multi-1
description: >-
  Multi-objective scenario 1 (Section 6.4, Fig. 35), positions from the paper: 5 m cell,
  start (2.0, 0), fault (4.0, 5.0), static obstacle at (2.5, 2.5), moving obstacle along y
  = 2.0 from the right, starting with the robot. The robot first avoids the moving
  obstacle, then the static one. OUR CHOICES: static r 0.2 m; moving r 0.15 m from (4.6,
  2.0) at 0.1 m/s to the left for 40 s.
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
  pillar: {radius_m: 0.2, position: {x: 2.5, y: 2.5}}
  cart:
    radius_m: 0.15
    position: {x: 4.6, y: 2.0}
    motion: {velocity_mps: {x: -0.1, y: 0.0}, start_s: 0, stop_s: 40}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 150
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.4, Figure 35 (multi-objective scenario 1)
  min_obstacle_clearance_m: {pillar: 0.140, cart: 0.128}
  min_equipment_clearance_m: 0.102
  final_fault_distance_m: 0.121
  expect: {priority_sequence: [cart, pillar]}
