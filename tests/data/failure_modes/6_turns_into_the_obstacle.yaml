# Failure mode 6 (issue 10): a walker from the left at 0.15 m/s toward the robot's front-
# right; the robot steered 16 deg left, toward it, and was hit (before the fix). Copied
# unchanged but for the name from moving-1000-0014.yaml (fuzzy-diag worlds generate
# --family moving --seed 1000).
schema_version: 1
name: failure-6-turns-into-the-obstacle
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 14): a 4.91 x 3.46 m cell,
  fault at (0, 0.309), start (2.472, 2.242) heading -70.3 deg. One moving obstacle, overtaking.'
seed: 14
world:
  width_m: 4.91
  height_m: 3.46
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 0.309}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.472, y: 2.242, heading_deg: -70.3}
obstacles:
  walker:
    radius_m: 0.109
    position: {x: 3.64, y: 2.653}
    motion:
      velocity_mps: {x: -0.1266, y: -0.131}
      start_s: 0.0
      stop_s: 18.1
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: overtaking, seed: 1000, index: 14, generator: fuzzy-diag worlds 1}
