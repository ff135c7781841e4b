# Navigating into a walker's path (issue 10, eighth round): the robot navigates past a
# pillar (the priority obstacle, more urgent than the walker by the urgency table but not
# calling for avoidance) while a walker crosses from its left on a collision course that
# standing still would let by. Navigation had no give-way: the robot drove on and the
# walker hit it (collision after 11.9 s). With navigation.yaml's give_way rule it brakes
# (N_GIVE), lets the walker by and arrives clean.
# Copied unchanged but for the name from mixed-2100-0112.yaml (fuzzy-diag worlds generate
# --family mixed --n 400 --seed 2100; a validation seed: never tuned on, not the held-out 5000).
schema_version: 1
name: give-b-navigated-past-a-pillar-into-a-crossing-walker
description: 'Generated (fuzzy-diag worlds 1; family mixed, seed 2100, world 112): a 4.3 x 3.67 m cell,
  fault at (4.3, 0.123), start (2.375, 0.62) heading 74.3 deg. One static obstacle near the route. One
  moving obstacle, crossing.'
seed: 112
world:
  width_m: 4.3
  height_m: 3.67
  equipment_walls: [left, top, right]
  protection_margin_m: 0.3
fault:
  position: {x: 4.3, y: 0.123}
  strength: 1.0
sensing: {microphone_noise_rel: 0.0}
robot:
  profile: robocar-1-10
  start: {x: 2.375, y: 0.62, heading_deg: 74.3}
obstacles:
  pillar:
    radius_m: 0.15
    position: {x: 2.728, y: 0.435}
  walker:
    radius_m: 0.198
    position: {x: 2.088, y: 3.422}
    motion:
      velocity_mps: {x: 0.0762, y: -0.1827}
      start_s: 0.0
      stop_s: 17.4
controller: {hierarchy: 'builtin:diagnostic_robot'}
sim:
  step_s: 0.05
  time_limit_s: 150.0
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 5.0}
generated: {family: mixed, kind: crossing, seed: 2100, index: 112, generator: fuzzy-diag worlds 1}
