schema_version: 1
name: static-2
description: >-
  Static scenario 2 (Fig. 28), all positions from the paper: start (0.5, 0), fault (0.0,
  2.5) on the left wall, static obstacle r 0.2 m at (0.5, 1.5) dead ahead. Near the
  equipment (d_boundary Near) Table 3 avoids away from the equipment, i.e. to the right,
  then the robot returns to the left wall.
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
  pillar: {radius_m: 0.2, position: {x: 0.5, y: 1.5}}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.2, Figure 28 (static scenario 2)
  min_obstacle_clearance_m: 0.111
  min_equipment_clearance_m: 0.104
  final_fault_distance_m: 0.146
