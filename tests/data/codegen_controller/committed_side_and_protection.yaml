# For tests/test_codegen_controller.py: a world in which the Python controller passes a slow
# walker on a committed side (a tie within dodge_tie_m settled by the side chosen before) and
# then sits inside the protection boundary with the traction capped by equipment_protection.
# Copied unchanged from moving-1000-0019.yaml (fuzzy-diag worlds generate --family moving --seed 1000).
schema_version: 1
name: moving-1000-0019
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 19): a 4.73 x 4.4 m cell,
  fault at (0.091, 4.4), start (1.137, 1.907) heading -104.5 deg. One moving obstacle, slow-ahead.'
seed: 19
world:
  width_m: 4.73
  height_m: 4.4
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.091, y: 4.4}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.137, y: 1.907, heading_deg: -104.5}
obstacles:
  walker:
    radius_m: 0.122
    position: {x: 0.87, y: 2.428}
    motion:
      velocity_mps: {x: -0.0317, y: 0.0534}
      start_s: 0.0
      stop_s: 22.0
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: slow-ahead, seed: 1000, index: 19, generator: fuzzy-diag worlds 1}
