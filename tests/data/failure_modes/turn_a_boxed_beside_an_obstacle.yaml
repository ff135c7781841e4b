# Boxed (issue 10, fifth round): static avoidance held the robot straight beside the pillar
# (abeam, 75 deg off) with the fault beyond it, because the beside-obstacle columns never
# turned toward the obstacle's side; the wall ahead on the other side (43 deg off) stopped it
# inside the protection boundary for good (stalled 59 cm from the fault). A full-lock turn
# toward the pillar's side cleared it: turn_clearance Clear now lets HP/HN steer for the fault.
# Copied unchanged but for the name from static-1800-0043.yaml
# (fuzzy-diag worlds generate --family static --n 200 --seed 1800; a tuning seed).
schema_version: 1
name: turn-a-boxed-beside-an-obstacle
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1800, world 43): a 3.39 x 3.6 m cell,
  fault at (3.39, 0.693), start (2.452, 0.829) heading -111.7 deg. One static obstacle near the route.'
seed: 43
world:
  width_m: 3.39
  height_m: 3.6
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.39, y: 0.693}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.452, y: 0.829, heading_deg: -111.7}
obstacles:
  pillar:
    radius_m: 0.134
    position: {x: 2.685, y: 0.516}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1800, index: 43, generator: fuzzy-diag worlds 1}
