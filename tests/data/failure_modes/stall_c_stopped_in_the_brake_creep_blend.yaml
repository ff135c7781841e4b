# Stall cause C (issue 10, fifth round): the top-right corner's right wall 48 deg ahead-left at
# the protection boundary, the fault 1.2 m along it to the right. Navigation turned away at
# full lock, but at 48 deg equipment_protection's HeadOn (brake) and Steep (creep out) both
# held, and their weighted mean braked: the robot stopped, and a stopped robot cannot turn
# (no reverse gear), so it stayed there for good, stalled 117 cm from the fault (STEEP_DEG
# 55). Copied unchanged but for the name from navigation-1700-0137.yaml
# (fuzzy-diag worlds generate --family navigation --n 200 --seed 1700; a tuning seed).
schema_version: 1
name: stall-c-stopped-in-the-brake-creep-blend
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1700, world 137): a 4.11 x 4.24
  m cell, fault at (4.11, 2.162), start (2.94, 3.503) heading 69.2 deg.'
seed: 137
world:
  width_m: 4.11
  height_m: 4.24
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 4.11, y: 2.162}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.94, y: 3.503, heading_deg: 69.2}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1700, index: 137, generator: fuzzy-diag worlds 1}
