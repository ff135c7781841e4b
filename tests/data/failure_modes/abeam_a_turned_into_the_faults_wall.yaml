# Turning into the fault's wall (issue 10, sixth round): the robot starts 0.74 m from a
# fault on the left wall, facing away (the fault 100 deg right of its heading, the wall
# 0.43 m beyond the protection boundary on that side). With the fault-behind ramp fully
# from 120 deg the equipment side weighed a third and the robot turned toward the fault,
# into that wall: it met it at 45 deg, 0.75 m short of the fault, and stopped for good.
# navigation.yaml's BEHIND_SPAN_DEG 15 (fully from 105 deg) turns it away, round, and in.
# Copied unchanged but for the name from navigation-1700-0034.yaml (fuzzy-diag worlds
# generate --family navigation --n 200 --seed 1700; a tuning seed).
schema_version: 1
name: abeam-a-turned-into-the-faults-wall
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1700, world 34): a 3.18 x 3.5 m
  cell, fault at (0, 2.508), start (0.738, 2.571) heading -70.9 deg.'
seed: 34
world:
  width_m: 3.18
  height_m: 3.5
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.508}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.738, y: 2.571, heading_deg: -70.9}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1700, index: 34, generator: fuzzy-diag worlds 1}
