# yaml-language-server: $schema=../../docs/schemas/tune.json
schema_version: 1
name: diagnostic_robot
description: >-
  Tunes the diagnostic robot's navigation (every constant of navigation.yaml: steering,
  traction and braking levels, the d_boundary and delta_theta breakpoints) and the
  switching threshold on generated worlds of all four families, and checks the result on
  held-out worlds nobody tuned on. Most failures of the hand-tuned files on random worlds
  are equipment contacts while approaching a wall at a random heading, which is
  navigation's business. The paper's Section 6 scenarios are in the training suite so that
  what the random worlds teach does not cost the paper's goals. A modest budget (10
  generations of 8 on 33 worlds) for a 2-core machine with --jobs 2; raise generations
  and the suites for a real study. Seeds: training 2000 (2000-4999 are for tuning); held-out 4000
  (seeds from 5000 are kept for final reports: do not tune or select on them).

hierarchy: builtin:diagnostic_robot

parameters:
  # Every constant of navigation.yaml within +-30 % of its hand-tuned value, but for two:
  # L6 may not pass the steering lock (26.57 deg, the output's range), and D_VN = 0 has
  # empty relative bounds (a constant at 0 would be left out of "all": the report's notes
  # would say so), so both are named with bounds of their own.
  - {file: navigation, constants: all, relative: 0.3, exclude: [L6, D_VN]}
  - {file: navigation, constant: L6, min: 20.0, max: 26.5}
  - {file: navigation, constant: D_VN, min: 0.0, max: 0.05}
  # The necessity above which the robot avoids (paper: T_avoid = 0.5).
  - {hierarchy: switching.avoid_threshold, min: 0.4, max: 0.6}

constraints:
  keep_term_order: true          # the d_boundary and delta_theta terms keep their order
  increasing:                    # the ladders stay ladders
    - [navigation.L1, navigation.L2, navigation.L3, navigation.L4, navigation.L5, navigation.L6]
    - [navigation.P1, navigation.P2, navigation.P3, navigation.P4, navigation.P5, navigation.P6]
    - [navigation.N4, navigation.N3, navigation.N2, navigation.N1]
  repair_penalty: 1.0

train:
  generated:
    - {family: navigation, seed: 2000, n: 4}
    - {family: static, seed: 2000, n: 4}
    - {family: moving, seed: 2000, n: 4}
    - {family: mixed, seed: 2000, n: 4}
  # The paper's Section 6 scenarios train too: tuned on random worlds alone, an earlier run
  # of this file cut held-out contacts by half but lost five of the paper's goals.
  scenarios: [builtin:paper/nav-a, builtin:paper/nav-b, builtin:paper/nav-c, builtin:paper/nav-d,
              builtin:paper/nav-e, builtin:paper/nav-f, builtin:paper/static-1, builtin:paper/static-2,
              builtin:paper/static-3, builtin:paper/moving-1, builtin:paper/moving-2, builtin:paper/moving-3,
              builtin:paper/moving-4, builtin:paper/moving-5, builtin:paper/moving-6, builtin:paper/multi-1,
              builtin:paper/multi-2]

validation:                      # held out: never seen by the optimiser
  generated:
    - {family: navigation, seed: 4000, n: 25}
    - {family: static, seed: 4000, n: 25}
    - {family: moving, seed: 4000, n: 25}
    - {family: mixed, seed: 4000, n: 25}

objective:
  # Counted first: one more contact always costs more than any change of the terms below.
  collisions: {equipment_contact: 1, obstacle_contact: 1}
  terms:
    - {metric: not_clean, weight: 1.0}                       # arrived with >= 5 cm to everything
    - {metric: final_distance, weight: 0.5, cap_m: 1.0}      # front centre to fault at the end
    - {metric: equipment_clearance, weight: 0.2, margin_m: 0.10}
    - {metric: obstacle_clearance, weight: 0.2, margin_m: 0.10}
    - {metric: time, weight: 0.05}
    - {metric: mode_switches, weight: 0.02, cap: 20}

optimiser:
  method: cma_es
  generations: 10
  population: 8
  seed: 2000
  sigma: 0.25
