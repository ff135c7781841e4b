# Failure 12 (issue 10, this session's stalls): the robot starts 0.2 m from the top wall's
# protection boundary, facing it obliquely, with the fault far behind. The generator's
# fairness check (scenarios/fairness.py can_turn_away) makes sure a turn at the steering
# lock (26.57 deg) clears the equipment; the controller turned at 25 deg (navigation L6,
# protection LOCK_DEG), met the boundary mid-turn and stalled 3.9 m from the fault (before
# the fix: both at 26.5 deg). Copied unchanged but for the name from static-1600-0071.yaml
# (fuzzy-diag worlds generate --family static --seed 1600).
schema_version: 1
name: 12-turns-short-of-the-lock
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1600, world 71): a 3.35 x 3.71 m cell,
  fault at (0, 0.25), start (2.467, 3.007) heading 85.3 deg. One static obstacle near the route.'
seed: 71
world:
  width_m: 3.35
  height_m: 3.71
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 0.25}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.467, y: 3.007, heading_deg: 85.3}
obstacles:
  pillar:
    radius_m: 0.165
    position: {x: 1.205, y: 1.249}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1600, index: 71, generator: fuzzy-diag worlds 1}
