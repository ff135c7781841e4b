# A narrow gap grazed (issue 10, eighth round): a pillar 0.45 m from the top wall, the fault
# on that wall beyond it, the robot starting beside the pillar. The gap was counted open
# (0.445 m needed) and the robot squeezed through it, passing the pillar at 3.1 cm; with
# PASS_GAP_SLACK_M it passes on the pillar's open side (16.6 cm) and arrives.
# Copied unchanged but for the name from static-1800-0114.yaml (fuzzy-diag worlds generate
# --family static --n 200 --seed 1800; a tuning seed).
schema_version: 1
name: gap-b-grazed-a-pillar-in-a-narrow-gap
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1800, world 114): a 4.21 x 4.84 m cell,
  fault at (1.817, 4.84), start (0.525, 3.431) heading 51.4 deg. One static obstacle near the route.'
seed: 114
world:
  width_m: 4.21
  height_m: 4.84
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 1.817, y: 4.84}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.525, y: 3.431, heading_deg: 51.4}
obstacles:
  pillar:
    radius_m: 0.222
    position: {x: 1.157, y: 4.166}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1800, index: 114, generator: fuzzy-diag worlds 1}
