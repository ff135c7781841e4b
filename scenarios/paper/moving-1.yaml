schema_version: 1
name: moving-1
description: >-
  Dynamic scenario 1 (Section 6.3, Fig. 30a): an obstacle approaching head-on, the fault
  straight ahead; left and right are equivalent and the robot turns left (the paper's tie-
  break). OUR CHOICES (the paper gives no positions, size or speed): 5 m cell, start (2.5,
  0), fault (2.5, 5.0); obstacle r 0.15 m starting at (2.5, 3.0) moving straight down at
  0.07 m/s for 40 s. In the 3 m cell the avoidance leaves the robot too close to the top
  wall for a square approach (it hit the wall), and at 0.1 m/s the best clearance we
  reached was 3.3-3.9 cm (below our 5 cm bar).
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
    position: {x: 2.5, y: 3.0}
    motion: {velocity_mps: {x: 0.0, y: -0.07}, start_s: 0, stop_s: 40}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 30a (dynamic scenario 1)
  min_obstacle_clearance_m: 0.088
  min_equipment_clearance_m: 0.060
  final_fault_distance_m: 0.180
  expect: {avoids_to: left}
