# Failure mode 5 (issue 10): a walker crossing at 0.1 m/s; the robot braked to a stop in
# its path and was hit standing (before the fix). Copied unchanged but for the name from
# moving-1000-0004.yaml (fuzzy-diag worlds generate --family moving --seed 1000).
schema_version: 1
name: failure-5-stops-in-a-crossing-path
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 4): a 4.3 x 3.92 m cell,
  fault at (0, 2.949), start (1.108, 2.667) heading 162.9 deg. One moving obstacle, crossing.'
seed: 4
world:
  width_m: 4.3
  height_m: 3.92
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.949}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.108, y: 2.667, heading_deg: 162.9}
obstacles:
  walker:
    radius_m: 0.115
    position: {x: 0.991, y: 3.384}
    motion:
      velocity_mps: {x: -0.0437, y: -0.0909}
      start_s: 0.0
      stop_s: 18.9
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: crossing, seed: 1000, index: 4, generator: fuzzy-diag worlds 1}
