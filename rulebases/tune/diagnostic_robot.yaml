# yaml-language-server: $schema=../../docs/schemas/tune.json
schema_version: 1
name: diagnostic_robot
description: >-
  Tunes the diagnostic robot's avoidance and arrival on generated worlds of all four
  families and checks the result on held-out worlds nobody tuned on. What is tuned is
  what the remaining failures of the hand-tuned files point at (issue 10's held-out
  table: most failures are stalls at the protection boundary after an avoidance
  manoeuvre, a few obstacle contacts): static avoidance's steering levels and its
  breached-level breakpoints, navigation's turning ladder and its square-approach
  (Arrival) constants, the switching thresholds, the static safety radius's sensor
  margin and the clearance the dodge asks for. Equipment protection is not tuned: it is
  the backstop that no candidate may weaken. The paper's Section 6 scenarios are in the
  training suite so that what the random worlds teach does not cost the paper's goals
  (tuned on random worlds alone, an earlier run of this file lost five of them).
  Budget for a 2-core machine with --jobs 2: 8 generations of 10 on 417 worlds (a first
  run with 40 worlds per family fitted them and gained nothing held out); raise it for a
  real study. Seeds: training 2000 and held-out 4000 (2000-4999 are for tuning;
  seeds from 5000 are kept for final reports: do not tune or select on them).

hierarchy: builtin:diagnostic_robot

parameters:
  # Static avoidance: the turning ladder (L3E stays at the lock) and where its E, PC and S
  # levels begin (breached = d_obs / R_safe).
  - {file: static_avoidance, constant: L1, relative: 0.3}
  - {file: static_avoidance, constant: L2, relative: 0.3}
  - {file: static_avoidance, constant: L3, min: 18.0, max: 26.5}
  - {file: static_avoidance, constant: L1E, relative: 0.3}
  - {file: static_avoidance, constant: L2E, relative: 0.25}
  - {file: static_avoidance, constant: B_PC, min: 0.45, max: 0.8}
  - {file: static_avoidance, constant: B_S, min: 1.1, max: 1.7}
  # Navigation: the turning ladder below the lock (L6 stays at the lock), and the arrival.
  - {file: navigation, constant: L1, relative: 0.3}
  - {file: navigation, constant: L2, relative: 0.3}
  - {file: navigation, constant: L3, relative: 0.25}
  - {file: navigation, constant: L4, relative: 0.2}
  - {file: navigation, constant: L5, min: 19.0, max: 26.0}
  - {file: navigation, constant: D_APPROACH, min: 0.4, max: 0.8}
  - {file: navigation, constant: D_AWAY, min: 0.85, max: 1.4}
  - {file: navigation, constant: K_ARRIVE, min: 0.6, max: 1.6}
  # Switching (release below avoid by construction: the ranges do not overlap) and sizes.
  # (issue 10's third round moved release 0.40 -> 0.47 by hand: the earlier range, 0.30-0.44,
  # did not reach it)
  - {hierarchy: switching.avoid_threshold, min: 0.49, max: 0.6}
  - {hierarchy: switching.release_threshold, min: 0.35, max: 0.48}
  - {hierarchy: safety_boundary.sensor_error_m, min: 0.25, max: 0.45}
  - {hierarchy: moving_obstacles.dodge_clearance_m, min: 0.07, max: 0.16}

constraints:
  keep_term_order: true          # breached's E, PC, S and d_boundary's terms keep their order
  increasing:                    # the ladders stay ladders
    - [static_avoidance.L1, static_avoidance.L2, static_avoidance.L3]
    - [static_avoidance.L1E, static_avoidance.L2E]
    - [navigation.L1, navigation.L2, navigation.L3, navigation.L4, navigation.L5]
    - [navigation.D_APPROACH, navigation.D_AWAY]
  repair_penalty: 1.0

train:
  generated:
    - {family: navigation, seed: 2000, n: 100}
    - {family: static, seed: 2000, n: 100}
    - {family: moving, seed: 2000, n: 100}
    - {family: mixed, seed: 2000, n: 100}
  scenarios: [builtin:paper/nav-a, builtin:paper/nav-b, builtin:paper/nav-c, builtin:paper/nav-d,
              builtin:paper/nav-e, builtin:paper/nav-f, builtin:paper/static-1, builtin:paper/static-2,
              builtin:paper/static-3, builtin:paper/moving-1, builtin:paper/moving-2, builtin:paper/moving-3,
              builtin:paper/moving-4, builtin:paper/moving-5, builtin:paper/moving-6, builtin:paper/multi-1,
              builtin:paper/multi-2]

validation:                      # held out: never seen by the optimiser
  generated:
    - {family: navigation, seed: 4000, n: 50}
    - {family: static, seed: 4000, n: 50}
    - {family: moving, seed: 4000, n: 50}
    - {family: mixed, seed: 4000, n: 50}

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
  generations: 8
  population: 10
  seed: 2000
  sigma: 0.25
