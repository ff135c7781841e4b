# S level (issue 10, fifth round): a head-on walker; the dodge said 'let it pass' (way out
# behind) while the walker was still outside the safety boundary (breached 1.0-1.35), where
# the S level's P5 outvoted the PC level's brake and the robot drove on toward its path: the
# walker passed it at 4.5 cm. The S level now brakes too where the way out is behind.
# Copied unchanged but for the name from moving-1600-0077.yaml
# (fuzzy-diag worlds generate --family moving --n 200 --seed 1600; a tuning seed).
schema_version: 1
name: wait-b-drove-on-at-the-s-level
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1600, world 77): a 3.26 x 4.34 m cell,
  fault at (3.26, 0.788), start (0.825, 1.129) heading 20.6 deg. One moving obstacle, head-on.'
seed: 77
world:
  width_m: 3.26
  height_m: 4.34
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 3.26, y: 0.788}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 0.825, y: 1.129, heading_deg: 20.6}
obstacles:
  walker:
    radius_m: 0.143
    position: {x: 2.726, y: 0.745}
    motion:
      velocity_mps: {x: -0.1454, y: 0.066}
      start_s: 0.0
      stop_s: 16.3
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: head-on, seed: 1600, index: 77, generator: fuzzy-diag worlds 1}
