# Pass-side tie (issue 10, fifth round): the pillar starts 26 cm ahead, 5 deg off (inside the
# tie band), the fault 18 deg left. The tie went to the fault's side (left), whose full-lock
# turn sweeps within 2.7 cm of the pillar; the right turn keeps 9 cm. The robot hit the pillar.
# static_pass_side now takes the side whose full-lock turn leaves more room.
# Copied unchanged but for the name from static-1600-0137.yaml
# (fuzzy-diag worlds generate --family static --n 200 --seed 1600; a tuning seed).
schema_version: 1
name: tie-a-turns-where-the-lock-clears
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1600, world 137): a 4.79 x 3.22 m cell,
  fault at (0, 0.489), start (2.464, 0.229) heading 155.7 deg. One static obstacle near the route.'
seed: 137
world:
  width_m: 4.79
  height_m: 3.22
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 0.489}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.464, y: 0.229, heading_deg: 155.7}
obstacles:
  pillar:
    radius_m: 0.209
    position: {x: 1.816, y: 0.456}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1600, index: 137, generator: fuzzy-diag worlds 1}
