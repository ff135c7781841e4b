schema_version: 1
name: nav-e
description: >-
  Left-boundary navigation (Fig. 26e). OUR CHOICE: start (1.5, 0), fault in the middle of
  the left wall (0.0, 1.5): a 90-degree left turn to face the wall.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 0.0, y: 1.5}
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
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.1, Table 11, Figure 26e
  min_equipment_clearance_m: 0.068
  final_fault_distance_m: 0.111
