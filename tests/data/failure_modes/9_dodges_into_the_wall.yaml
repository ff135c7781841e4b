# Moving-obstacle cause 2 (issue 10): the robot starts 0.12 m outside the left wall's protection
# boundary, a walker comes head-on and passes on its right; the geometric way out (theta_dodge
# 90-115 deg) pointed at the wall: with the dodge at full speed the robot ran into the boundary
# facing the equipment and stalled there, 1.45 m from the fault (before the fix). Copied unchanged
# but for the name from moving-1000-0009.yaml (fuzzy-diag worlds generate --family moving --seed 1000).
schema_version: 1
name: failure-9-dodges-into-the-wall
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 9): a 3.35 x 4.84 m cell,
  fault at (0, 2.425), start (0.423, 0.5) heading 89.6 deg. One moving obstacle, head-on.'
seed: 9
world:
  width_m: 3.35
  height_m: 4.84
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.425}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.423, y: 0.5, heading_deg: 89.6}
obstacles:
  walker:
    radius_m: 0.144
    position: {x: 0.406, y: 1.869}
    motion:
      velocity_mps: {x: 0.0346, y: -0.084}
      start_s: 0.0
      stop_s: 19.9
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: head-on, seed: 1000, index: 9, generator: fuzzy-diag worlds 1}
