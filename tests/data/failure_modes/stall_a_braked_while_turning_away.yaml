# Stall cause A (issue 10, arrive): at the protection boundary with the top wall 53-55 deg
# ahead-left and the fault 1.3 m along it to the right, equipment_protection steered the
# robot hard away (-25 deg) but braked it, because navigation had asked for only -5 deg and
# the creep-out rule looked at that request; stopped, the robot could not turn and stalled
# 126 cm from the fault (before the fix). Copied unchanged but for the name from
# navigation-1000-0029.yaml (fuzzy-diag worlds generate --family navigation --seed 1000).
schema_version: 1
name: stall-a-braked-while-turning-away
description: 'Generated (fuzzy-diag worlds 1; family navigation, seed 1000, world 29): a 3.7 x 3.03 m
  cell, fault at (2.24, 3.03), start (0.73, 1.785) heading 159.6 deg.'
seed: 29
world:
  width_m: 3.7
  height_m: 3.03
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 2.24, y: 3.03}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.73, y: 1.785, heading_deg: 159.6}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: navigation, kind: none, seed: 1000, index: 29, generator: fuzzy-diag worlds 1}
