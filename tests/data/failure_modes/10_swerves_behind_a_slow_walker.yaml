# Moving-obstacle cause 3 (issue 10): a walker 0.06 m/s ahead the same way; each time the robot
# closed in, theta_dodge (perpendicular to the walker's path) swerved it out at full lock, navigation
# turned it back behind the walker (10 mode switches) until the walker stopped in front of the fault;
# the robot ended stalled at the boundary 0.57 m from the fault (before the fix). Copied unchanged
# but for the name from moving-1000-0003.yaml (fuzzy-diag worlds generate --family moving --seed 1000).
# After the dodge fixes (full speed; no way out into near equipment) it arrives clean, but still
# with about 10 mode switches: carrying on whenever carrying on is safe (tried) cut them to 4 here
# and cost 2-3 clean successes on 100 moving / mixed worlds; standing whenever standing is safe
# for the 10 s horizon (tried) made the head-on robot of Section 6 moving-1 wait in the path.
schema_version: 1
name: failure-10-swerves-behind-a-slow-walker
description: 'Generated (fuzzy-diag worlds 1; family moving, seed 1000, world 3): a 4.64 x 4.07 m cell,
  fault at (4.102, 4.07), start (2.115, 1.596) heading 13.2 deg. One moving obstacle, slow-ahead.'
seed: 3
world:
  width_m: 4.64
  height_m: 4.07
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 4.102, y: 4.07}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.115, y: 1.596, heading_deg: 13.2}
obstacles:
  walker:
    radius_m: 0.101
    position: {x: 2.561, y: 1.991}
    motion:
      velocity_mps: {x: 0.0355, y: 0.0471}
      start_s: 0.0
      stop_s: 37.4
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: moving, kind: slow-ahead, seed: 1000, index: 3, generator: fuzzy-diag worlds 1}
