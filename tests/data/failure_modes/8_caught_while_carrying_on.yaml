# Moving-obstacle cause 1 (issue 10): a head-on walker at 0.14 m/s passing behind-beside the
# robot; theta_dodge said carry on (ahead), the dodge table drove at P5 (0.09 m/s, from 0.07) while
# the prediction assumed v_max, and the walker caught the robot from behind-left (collision, before
# the fix). Copied unchanged but for the name from moving-1000-0041.yaml (fuzzy-diag worlds generate
# --family moving --seed 1000).
schema_version: 1
name: failure-8-caught-while-carrying-on
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 41): a 3.36 x 4.12 m cell,
  fault at (0, 1.989), start (1.083, 0.401) heading -49.9 deg. One moving obstacle, head-on.'
seed: 41
world:
  width_m: 3.36
  height_m: 4.12
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 1.989}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.083, y: 0.401, heading_deg: -49.9}
obstacles:
  walker:
    radius_m: 0.167
    position: {x: 0.484, y: 1.932}
    motion:
      velocity_mps: {x: 0.0944, y: -0.1094}
      start_s: 0.0
      stop_s: 15.7
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: head-on, seed: 1000, index: 41, generator: fuzzy-diag worlds 1}
