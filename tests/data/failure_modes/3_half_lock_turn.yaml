# Failure mode 3 (issue 10): facing away from the fault (152 deg behind) the robot turned
# at L3 = 15 deg, half the lock, and met a side wall (before the fix). Copied unchanged
# but for the name from navigation-1000-0000.yaml (fuzzy-diag worlds generate --family
# navigation --seed 1000).
schema_version: 1
name: failure-3-half-lock-turn
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1000, world 0): a 3.16 x 3.8 m cell,
  fault at (3.16, 3.691), start (2.384, 0.711) heading -76.3 deg.'
seed: 0
world:
  width_m: 3.16
  height_m: 3.8
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.16, y: 3.691}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.384, y: 0.711, heading_deg: -76.3}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1000, index: 0, generator: fuzzy-diag worlds 1}
