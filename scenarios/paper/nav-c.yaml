schema_version: 1
name: nav-c
description: >-
  Boundary-following navigation (Fig. 26c): the fault lies on the nearest equipment but
  some way along it, so Table 1 suppresses the steering (delta_theta Large) and the robot
  runs along the right wall's protection boundary before turning to face the fault. OUR
  CHOICE: start (2.0, 0), fault (3.0, 2.3). Starting 0.5 m from the wall (x = 2.5) the
  robot creeps into the protection zone at a shallow angle and ends 0.6-4 cm from the wall
  (see README, 'what we could not meet'); at 1.0 m it follows the boundary as the paper
  describes.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3

fault:
  position: {x: 3.0, y: 2.3}
  strength: 1.0

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 2.0, y: 0.0, heading_deg: 90}

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 120
  end: {arrive_radius_m: 0.30, stopped_speed_mps: 0.002, stopped_for_s: 1.0}

reference:
  source: Mu et al., Sensors 2025, 25(19), 6127, Section 6.1, Table 11, Figure 26c
  min_equipment_clearance_m: 0.076
  final_fault_distance_m: 0.256
