schema_version: 1
name: nav-b
description: >-
  Right-boundary navigation (Fig. 26b). OUR CHOICE: start in the middle of the bottom edge
  (1.5, 0), fault on the right wall at (3.0, 1.8): the fault is on the right equipment and
  the robot turns to face it, braking at the protection boundary. No obstacles.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 3.0, y: 1.8}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 1.5, y: 0.0, heading_deg: 90}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.1, Table 11, Figure 26b
  min_equipment_clearance_m: 0.109
  final_fault_distance_m: 0.232
