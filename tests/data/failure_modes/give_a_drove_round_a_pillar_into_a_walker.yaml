# Not giving way (issue 10, sixth round): the robot starts 23 cm from a pillar, in static
# avoidance of it, while a walker comes head-on 1.1 m off. Static avoidance sees only the
# pillar; it drove on round it into the walker's path and the walker passed at 1.7 cm.
# Carrying on met the walker (-12 cm) where standing kept 10 cm: static_avoidance.yaml's
# give_way now brakes the robot until the walker is by (it passes at 13.9 cm). Copied
# unchanged but for the name from mixed-1600-0109.yaml (fuzzy-diag worlds generate
# --family mixed --n 200 --seed 1600; a tuning seed).
schema_version: 1
name: give-a-drove-round-a-pillar-into-a-walker
description: 'Generated (fuzzy-diag worlds 1; family mixed, seed 1600, world 109): a 3.04 x 4.21 m cell,
  fault at (3.04, 1.415), start (0.865, 2.86) heading -59.2 deg. One static obstacle near the route. One
  moving obstacle, head-on.'
seed: 109
world:
  width_m: 3.04
  height_m: 4.21
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.04, y: 1.415}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.865, y: 2.86, heading_deg: -59.2}
obstacles:
  pillar:
    radius_m: 0.174
    position: {x: 1.455, y: 2.638}
  walker:
    radius_m: 0.106
    position: {x: 1.864, y: 1.881}
    motion:
      velocity_mps: {x: -0.1293, y: 0.0631}
      start_s: 0.0
      stop_s: 13.2
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: mixed, kind: head-on, seed: 1600, index: 109, generator: fuzzy-diag worlds 1}
