# Late engagement of a moving obstacle (issue 10, sixth round): a walker crossing from
# behind-right at 0.19 m/s. The dodge's carry-on prediction said from the start that
# carrying straight on would meet it, but the necessity (Table 8) reached T_avoid only at
# t = 8.25 s, and the walker passed the robot at 0.02 cm. switching.course_margin_m now
# enters dynamic avoidance once that prediction passes it within 10 cm (t = 5.8 s here,
# necessity 0.11). Copied unchanged but for the name from moving-1700-0080.yaml
# (fuzzy-diag worlds generate --family moving --n 200 --seed 1700; a tuning seed).
schema_version: 1
name: course-a-crossing-walker-seen-late
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1700, world 80): a 4.7 x 3 m cell, fault
  at (0, 2.685), start (1.833, 0.555) heading 162.3 deg. One moving obstacle, crossing.'
seed: 80
world:
  width_m: 4.7
  height_m: 3.0
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 0.0, y: 2.685}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 1.833, y: 0.555, heading_deg: 162.3}
obstacles:
  walker:
    radius_m: 0.166
    position: {x: 4.158, y: 1.916}
    motion:
      velocity_mps: {x: -0.1924, y: -0.0383}
      start_s: 0.0
      stop_s: 19.5
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: crossing, seed: 1700, index: 80, generator: fuzzy-diag worlds 1}
