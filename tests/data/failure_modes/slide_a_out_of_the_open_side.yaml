# Sliding mode (issue 10, fifth round): the fault behind the robot, a wall on one side about
# 1.1 m from its protection boundary, where navigation's fault-behind turn weighs 'toward the
# fault' and 'away from the wall in reach' the same. The sign of the full-lock turn flipped
# every few centimetres (70 flips between the locks), the robot drove about straight on, out
# of the cell's open side, and stalled 3.6 m from the fault. steering_prev (K_KEEP) now keeps
# the turn under way. Copied unchanged but for the name from navigation-1800-0031.yaml
# (fuzzy-diag worlds generate --family navigation --n 200 --seed 1800; a tuning seed).
schema_version: 1
name: slide-a-out-of-the-open-side
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1800, world 31): a 4.85 x 3.45 m
  cell, fault at (0.36, 3.45), start (0.96, 2.765) heading 6.4 deg.'
seed: 31
world:
  width_m: 4.85
  height_m: 3.45
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.36, y: 3.45}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.96, y: 2.765, heading_deg: 6.4}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1800, index: 31, generator: fuzzy-diag worlds 1}
