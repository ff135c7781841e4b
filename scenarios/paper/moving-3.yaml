schema_version: 1
name: moving-3
description: >-
  Dynamic scenario 3 (Fig. 31): start (1.5, 0), fault (1.5, 3.0) (paper); an obstacle
  crosses the robot's path laterally from the front-left and the robot brakes. OUR
  CHOICES: obstacle r 0.15 m from (0.5, 1.5) moving right at 0.1 m/s for 20 s (it ends at
  (2.5, 1.5)).
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 1.5, y: 3.0}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 1.5, y: 0.0, heading_deg: 90}

obstacles:
  walker:
    radius_m: 0.15
    position: {x: 0.5, y: 1.5}
    motion: {velocity_mps: {x: 0.1, y: 0.0}, start_s: 0, stop_s: 20}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 31 (dynamic scenario 3)
  min_obstacle_clearance_m: 0.384
  min_equipment_clearance_m: 0.169
  final_fault_distance_m: 0.169
