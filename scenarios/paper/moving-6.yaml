schema_version: 1
name: moving-6
description: >-
  Dynamic scenario 6 (Fig. 34): 3 m cell, start (0.5, 0), fault (0.0, 2.5) (paper); an
  obstacle crosses in front of the robot from the front-right and stops in front of the
  left-side equipment; the robot steers away from the equipment, brakes, then resumes
  navigation. OUR CHOICES: obstacle r 0.15 m from (2.0, 1.6) moving left at 0.1 m/s for 18
  s, stopping at (0.2, 1.6), 5 cm from the left wall.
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
  start: {x: 0.5, y: 0.0, heading_deg: 90}

obstacles:
  walker:
    radius_m: 0.15
    position: {x: 2.0, y: 1.6}
    motion: {velocity_mps: {x: -0.1, y: 0.0}, start_s: 0, stop_s: 18}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  # stopped_for_s 5: the robot may brake and wait for a moving obstacle to pass (paper 6.3);
  # a shorter wait would end the run as "stalled" while it waits.
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 5.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 34 (dynamic scenario 6)
  min_obstacle_clearance_m: 0.079
  min_equipment_clearance_m: 0.076
  final_fault_distance_m: 0.118
