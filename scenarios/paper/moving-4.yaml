schema_version: 1
name: moving-4
description: >-
  Dynamic scenario 4 (Fig. 32): 5 m cell, start (2.5, 0), fault (2.5, 5.0) (paper); an
  obstacle overtakes from behind along the robot's right side and later stops with little
  blockage; the robot returns to navigation once it recedes. OUR CHOICES: obstacle r 0.15
  m from (2.9, -1.2) (behind the start, below the open bottom edge) moving up at 0.2 m/s
  for 20 s, stopping at (2.9, 2.8). Known difference: our robot turns RIGHT here, the
  paper's left; with the obstacle closer behind (x 2.5-2.75) the Table 5 B-row sign makes
  the robot turn toward the obstacle's side and it was hit (see README).
seed: 1

world:
  width_m: 5.0
  height_m: 5.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 2.5, y: 5.0}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 2.5, y: 0.0, heading_deg: 90}

obstacles:
  walker:
    radius_m: 0.15
    position: {x: 2.9, y: -1.2}
    motion: {velocity_mps: {x: 0.0, y: 0.2}, start_s: 0, stop_s: 20}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 150
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 32 (dynamic scenario 4)
  min_obstacle_clearance_m: 0.221
  min_equipment_clearance_m: 0.102
  final_fault_distance_m: 0.278
  expect: {returns_to_navigation: true}
