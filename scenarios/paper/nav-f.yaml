schema_version: 1
name: nav-f
description: >-
  Left-boundary navigation (Fig. 26f): near the equipment with the fault not in the
  direction of the nearest equipment, the robot keeps boundary following without
  decelerating and stops near the fault. OUR CHOICE: start (1.2, 0), fault (0.0, 2.0) high
  on the left wall. (Closer starts, 0.5-0.8 m from the wall, end either too close to the
  wall or stopped 30-33 cm short: see README.)
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 0.0, y: 2.0}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 1.2, y: 0.0, heading_deg: 90}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.1, Table 11, Figure 26f
  min_equipment_clearance_m: 0.064
  final_fault_distance_m: 0.092
