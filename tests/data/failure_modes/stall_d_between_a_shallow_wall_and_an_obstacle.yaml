# Stall cause D (issue 10, fifth round): inside the protection boundary with the cell's right
# wall 79 deg ahead-left (nearly parallel), the pillar 70 deg ahead-right 21 cm away and the
# fault 8 deg ahead, 68 cm on. Static avoidance steered for the fault (toward the wall);
# equipment protection turned the robot back toward parallel but judged the traction by that
# request (the obstacle counted as "ahead" up to 90 deg) and braked; the robot stopped between
# the wall and the pillar and never moved again (stalled 68 cm from the fault). Copied
# unchanged but for the name from static-1700-0126.yaml
# (fuzzy-diag worlds generate --family static --n 200 --seed 1700; a tuning seed).
schema_version: 1
name: stall-d-between-a-shallow-wall-and-an-obstacle
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1700, world 126): a 3.69 x 3.32 m cell,
  fault at (3.69, 1.285), start (1.874, 2.788) heading 27.8 deg. One static obstacle near the route.'
seed: 126
world:
  width_m: 3.69
  height_m: 3.32
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.69, y: 1.285}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.874, y: 2.788, heading_deg: 27.8}
obstacles:
  pillar:
    radius_m: 0.174
    position: {x: 2.956, y: 1.857}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1700, index: 126, generator: fuzzy-diag worlds 1}
