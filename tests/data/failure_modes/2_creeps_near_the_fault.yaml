# Failure mode 2 (issue 10): at the boundary with the fault 12 deg to one side the robot
# kept moving at 2.4 cm/s until its footprint touched the equipment 22 cm from the fault
# (before the fix). Copied unchanged but for the name from navigation-1000-0055.yaml
# (fuzzy-diag worlds generate --family navigation --seed 1000).
schema_version: 1
name: failure-2-creeps-near-the-fault
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1000, world 55): a 4.69 x 4.35 m
  cell, fault at (2.742, 4.35), start (3.423, 1.137) heading -95.9 deg.'
seed: 55
world:
  width_m: 4.69
  height_m: 4.35
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 2.742, y: 4.35}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 3.423, y: 1.137, heading_deg: -95.9}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1000, index: 55, generator: fuzzy-diag worlds 1}
