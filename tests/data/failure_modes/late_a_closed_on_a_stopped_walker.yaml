# Late engagement (issue 10, fifth round): a walker stopped ahead of the robot; the necessity
# (Table 8) stayed below T_avoid (0.42 at 0.37 m, 8 deg off) and the robot navigated on until
# 0.22 m from it, where either full-lock turn passed it at 4-5 cm (2.9 cm in the run).
# switching.escape_margin_m now enters avoidance while the better full-lock turn still
# keeps 15 cm. Copied unchanged but for the name from mixed-1600-0160.yaml
# (fuzzy-diag worlds generate --family mixed --n 200 --seed 1600; a tuning seed).
schema_version: 1
name: late-a-closed-on-a-stopped-walker
description: 'Generated (fuzzy-diag worlds 1; family mixed, seed 1600, world 160): a 4.48 x 3.14 m cell,
  fault at (2.444, 3.14), start (0.704, 1.199) heading -27.4 deg. One static obstacle near the route.
  One moving obstacle, crossing.'
seed: 160
world:
  width_m: 4.48
  height_m: 3.14
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 2.444, y: 3.14}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.704, y: 1.199, heading_deg: -27.4}
obstacles:
  pillar:
    radius_m: 0.196
    position: {x: 1.506, y: 1.582}
  walker:
    radius_m: 0.114
    position: {x: 1.605, y: 2.976}
    motion:
      velocity_mps: {x: 0.0455, y: -0.1926}
      start_s: 0.0
      stop_s: 10.4
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: mixed, kind: crossing, seed: 1600, index: 160, generator: fuzzy-diag worlds 1}
