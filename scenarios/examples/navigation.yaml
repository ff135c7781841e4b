schema_version: 1
name: navigation
description: >
  Plain fault point search (Section 6.1): a 3 m cell whose left, top and right walls
  are equipment; the robot starts at rest on the bottom edge facing up and searches
  for a fault on the top wall, left of straight ahead. No obstacles.
seed: 1

world:
  width_m: 3.0
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3          # paper Sec. 3.3.1

fault:
  position: {x: 1.2, y: 3.0}        # on the top wall
  strength: 1.0                     # only ratios between microphones matter

sensing:
  microphone_noise_rel: 0.0

robot:
  profile: robocar-1-10
  start: {x: 1.5, y: 0.0, heading_deg: 90}   # footprint centre on the bottom edge

controller:
  hierarchy: builtin:diagnostic_robot

sim:
  step_s: 0.05
  time_limit_s: 90
  end:
    arrive_radius_m: 0.30           # the paper's success criterion
    stopped_speed_mps: 0.002
    stopped_for_s: 1.0
