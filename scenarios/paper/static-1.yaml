schema_version: 1
name: static-1
description: >-
  Static scenario 1 (Section 6.2, Fig. 27): as nav-d (fault (2.2, 3.0), our choice, see
  nav-d), with a static circular obstacle of radius 0.2 m at (1.5, 1.5) (paper). The robot
  avoids to the right, the side of the fault, then resumes navigation.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 2.2, y: 3.0}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 1.5, y: 0.0, heading_deg: 90}

obstacles:
  pillar: {radius_m: 0.2, position: {x: 1.5, y: 1.5}}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.2, Figure 27 (static scenario 1)
  min_obstacle_clearance_m: 0.120
  min_equipment_clearance_m: 0.092
  final_fault_distance_m: 0.119
