schema_version: 1
name: moving-5
description: >-
  Dynamic scenario 5 (Fig. 33): as moving-4 (5 m cell, start (2.5, 0), fault (2.5, 5.0)),
  with an obstacle approaching from the rear-left, starting with the robot. OUR CHOICES:
  obstacle r 0.15 m from (1.6, -0.9) moving up-right at (0.1, 0.1) m/s for 25 s. It passes
  behind/right of the robot; in our run its urgency never makes avoidance necessary (the
  paper's robot turned left and braked).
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
    position: {x: 1.6, y: -0.9}
    motion: {velocity_mps: {x: 0.1, y: 0.1}, start_s: 0, stop_s: 25}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 150
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 33 (dynamic scenario 5)
  min_obstacle_clearance_m: 0.514
  min_equipment_clearance_m: 0.074
  final_fault_distance_m: 0.146
