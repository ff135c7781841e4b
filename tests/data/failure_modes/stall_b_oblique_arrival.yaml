# Stall cause B (issue 10, arrive): heading for the fault itself (Table 1), the robot met the
# left wall's protection boundary heading 45 deg off the wall's normal (the fault 56 deg off
# it) and stopped there, its
# front centre 32 cm from the fault (stalled, before the fix). Copied unchanged but for the
# name from navigation-1001-0013.yaml (fuzzy-diag worlds generate --family navigation
# --seed 1001, a tuning seed).
schema_version: 1
name: stall-b-oblique-arrival
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1001, world 13): a 3.33 x 3.06 m
  cell, fault at (0, 1.095), start (2.141, 0.111) heading 10.5 deg.'
seed: 13
world:
  width_m: 3.33
  height_m: 3.06
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 1.095}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.141, y: 0.111, heading_deg: 10.5}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1001, index: 13, generator: fuzzy-diag worlds 1}
