schema_version: 1
name: nav-a
description: >-
  Close-range navigation (paper Fig. 26a; positions only in the figure). OUR CHOICE: start
  (2.2, 0) facing up, fault low on the right wall at (3.0, 0.9), about 1.1 m away, so the
  robot must turn right early and stop at the protection boundary facing the wall. No
  obstacles.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 3.0, y: 0.9}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 2.2, y: 0.0, heading_deg: 90}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.1, Table 11, Figure 26a
  min_equipment_clearance_m: 0.077
  final_fault_distance_m: 0.125
