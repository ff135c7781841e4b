schema_version: 1
name: moving-2
description: >-
  Dynamic scenario 2 (Fig. 30b): an obstacle approaching from the front-left; the robot
  turns right. OUR CHOICES: 5 m cell as moving-1, obstacle r 0.15 m starting at (1.0, 3.0)
  moving diagonally toward the robot's path at (0.05, -0.05) m/s for 40 s. Steeper or
  faster paths (e.g. from (0.6, 2.3) at (0.06, -0.08)) ended in a collision: the robot,
  braking to let the obstacle pass, stopped in its path.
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
    position: {x: 1.0, y: 3.0}
    motion: {velocity_mps: {x: 0.05, y: -0.05}, start_s: 0, stop_s: 40}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 30b (dynamic scenario 2)
  min_obstacle_clearance_m: 0.168
  min_equipment_clearance_m: 0.073
  final_fault_distance_m: 0.137
  expect: {avoids_to: right}
