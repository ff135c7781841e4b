schema_version: 1
name: moving-2
description: >-
  x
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
    position: {x: 0.6, y: 2.3}
    motion: {velocity_mps: {x: 0.06, y: -0.08}, start_s: 0, stop_s: 30}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.3, Figure 30b (dynamic scenario 2)
  min_obstacle_clearance_m: 0.168
  min_equipment_clearance_m: 0.073
  final_fault_distance_m: 0.137
  expect: {avoids_to: right}
