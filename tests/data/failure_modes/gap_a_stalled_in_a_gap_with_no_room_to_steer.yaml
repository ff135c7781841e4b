# A gap with no room to steer (issue 10, eighth round): a pillar 0.50 m from the left wall,
# the fault on that wall beyond it. The gap fits the robot passing parallel outside the
# protection boundary (margin + w/2 + 5 cm = 0.445 m) and static_pass_side counted it open:
# the robot turned into it at an angle, met the boundary and stopped 0.74 m from the fault.
# With PASS_GAP_SLACK_M (10 cm to steer) the gap is closed and the robot goes round the
# pillar's open side and arrives.
# Copied unchanged but for the name from static-1700-0147.yaml (fuzzy-diag worlds generate
# --family static --n 200 --seed 1700; a tuning seed).
schema_version: 1
name: gap-a-stalled-in-a-gap-with-no-room-to-steer
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1700, world 147): a 3.11 x 3.93 m cell,
  fault at (0, 2.062), start (1.31, 0.863) heading -80.2 deg. One static obstacle near the route.'
seed: 147
world:
  width_m: 3.11
  height_m: 3.93
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.062}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.31, y: 0.863, heading_deg: -80.2}
obstacles:
  pillar:
    radius_m: 0.239
    position: {x: 0.737, y: 1.48}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1700, index: 147, generator: fuzzy-diag worlds 1}
