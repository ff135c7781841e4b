# Waiting A (issue 10, fifth round): a walker coming down the route head-on; the robot
# stopped to let it pass (dynamic avoidance, theta_dodge behind), but braking at NB = -0.05
# it stopped 2.6 cm on from 0.07 m/s and the walker passed 4.6 cm from it: arrived, not
# clean. Braking at -0.10 it stops 1 cm sooner and the walker passes at 5.2 cm. Copied
# unchanged but for the name from moving-1600-0005.yaml
# (fuzzy-diag worlds generate --family moving --n 200 --seed 1600; a tuning seed).
schema_version: 1
name: wait-a-stops-short-of-a-head-on-path
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1600, world 5): a 3.77 x 3.43 m cell,
  fault at (0, 2.969), start (2.234, 0.06) heading 81.3 deg. One moving obstacle, head-on.'
seed: 5
world:
  width_m: 3.77
  height_m: 3.43
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.969}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.234, y: 0.06, heading_deg: 81.3}
obstacles:
  walker:
    radius_m: 0.156
    position: {x: 0.664, y: 2.572}
    motion:
      velocity_mps: {x: 0.1361, y: -0.1463}
      start_s: 0.0
      stop_s: 16.2
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: head-on, seed: 1600, index: 5, generator: fuzzy-diag worlds 1}
