# Failure mode 4 (issue 10): static avoidance picks the side of the obstacle that lies toward
# a nearby wall. The pillar stands 0.40 m from the right wall (less than the 0.3 m margin +
# half the robot's width + 5 cm = 0.445 m); the robot, 0.23 m from that wall's protection
# boundary, met it 10 deg left of its heading. The paper's cells turned it RIGHT, into the
# gap (SP: away from the obstacle; the Z rows, toward the fault and away from the wall,
# nearly cancelling): it stalled against the wall in static avoidance 2.06 m from the fault
# (branch safety). With pass_side the right side is closed and the left free: it passes
# left and arrives (14 cm). Copied unchanged but for the name from static-1005-0013.yaml
# (fuzzy-diag worlds generate --family static --seed 1005, a tuning seed).
schema_version: 1
name: failure-4-avoids-toward-the-wall
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1005, world 13): a 3.37 x 4.32 m cell,
  fault at (3.37, 3.598), start (2.819, 0.374) heading 63 deg. One static obstacle near the route.'
seed: 13
world:
  width_m: 3.37
  height_m: 4.32
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.37, y: 3.598}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.819, y: 0.374, heading_deg: 63.0}
obstacles:
  pillar:
    radius_m: 0.24
    position: {x: 2.729, y: 1.703}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1005, index: 13, generator: fuzzy-diag worlds 1}
