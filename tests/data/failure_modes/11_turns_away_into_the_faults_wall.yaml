# Failure 11 (issue 10, this session's stalls): a pillar stands beside the fault's approach;
# with the pillar beside the robot (theta_obs 30-90 deg) static avoidance followed the
# paper's Table 3 (turn away from it: MP -L1 / MN +L1), which here turned the robot into
# the fault's wall at an angle; equipment protection stopped it at the boundary and it
# stalled 78 cm from the fault (before the fix). Copied unchanged but for the name from
# static-1600-0148.yaml (fuzzy-diag worlds generate --family static --seed 1600).
schema_version: 1
name: 11-turns-away-into-the-faults-wall
description: 'Generated (fuzzy-diag worlds 1; family static, seed 1600, world 148): a 4.71 x 4.25 m cell,
  fault at (0.4, 4.25), start (1.462, 3.437) heading -12.6 deg. One static obstacle near the route.'
seed: 148
world:
  width_m: 4.71
  height_m: 4.25
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.4, y: 4.25}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.462, y: 3.437, heading_deg: -12.6}
obstacles:
  pillar:
    radius_m: 0.199
    position: {x: 0.909, y: 3.739}
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 120.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
generated: {family: static, kind: none, seed: 1600, index: 148, generator: fuzzy-diag worlds 1}
