# Failure mode 7 (issue 10): a slow walker ahead; the mode switched 283 times between
# navigation and the two avoidances and the run ended against the left wall (before the
# fix). Copied unchanged but for the name from moving-1000-0011.yaml (fuzzy-diag worlds
# generate --family moving --seed 1000).
schema_version: 1
name: failure-7-mode-chatter
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 11): a 4.28 x 4.55 m cell,
  fault at (0, 3.295), start (2.553, 0.405) heading 67.5 deg. One moving obstacle, slow-ahead.'
seed: 11
world:
  width_m: 4.28
  height_m: 4.55
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 3.295}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.553, y: 0.405, heading_deg: 67.5}
obstacles:
  walker:
    radius_m: 0.166
    position: {x: 2.196, y: 1.028}
    motion:
      velocity_mps: {x: -0.0324, y: 0.0599}
      start_s: 0.0
      stop_s: 41.6
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: slow-ahead, seed: 1000, index: 11, generator: fuzzy-diag worlds 1}
