# Failure mode 1 (issue 10): inside the protection boundary, equipment 45 deg front-left,
# fault 33 deg right (delta_theta 78, Large): the paper's tables crept on at P1 with -5
# deg steering into the equipment (contact at 5 cm/s before the fix). Copied unchanged but
# for the name from navigation-1000-0003.yaml (fuzzy-diag worlds generate --family
# navigation --seed 1000).
schema_version: 1
name: failure-1-creeps-into-equipment
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1000, world 3): a 3.69 x 3.64 m
  cell, fault at (2.564, 3.64), start (2.29, 0.508) heading -144.6 deg.'
seed: 3
world:
  width_m: 3.69
  height_m: 3.64
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 2.564, y: 3.64}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.29, y: 0.508, heading_deg: -144.6}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1000, index: 3, generator: fuzzy-diag worlds 1}
