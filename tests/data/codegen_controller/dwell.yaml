# For tests/test_codegen_controller.py: a world in which the mode stays in avoidance for the
# minimum dwell although the necessity has fallen below the release threshold (the switching
# hysteresis). Copied unchanged from moving-1000-0023.yaml (fuzzy-diag worlds generate --family
# moving --seed 1000).
schema_version: 1
name: moving-1000-0023
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 23): a 3.55 x 4.51 m cell,
  fault at (3.55, 3.603), start (1.859, 0.5) heading 86.4 deg. One moving obstacle, slow-ahead.'
seed: 23
world:
  width_m: 3.55
  height_m: 4.51
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.55, y: 3.603}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.859, y: 0.5, heading_deg: 86.4}
obstacles:
  walker:
    radius_m: 0.174
    position: {x: 2.292, y: 1.456}
    motion:
      velocity_mps: {x: 0.0146, y: 0.0531}
      start_s: 0.0
      stop_s: 41.3
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: slow-ahead, seed: 1000, index: 23, generator: fuzzy-diag worlds 1}
