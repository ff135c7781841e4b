schema_version: 1
name: diagnostic_robot_tuned
description: >-
  The diagnostic robot's hierarchy (builtin:diagnostic_robot) with the levels, breakpoints
  and thresholds that `fuzzy-diag tune builtin:diagnostic_robot` learned on generated worlds
  (issue 14; CMA-ES, 8 generations of 10, seed 2000, 417 training worlds: seed 2000, 100
  per family, and the 17 Section 6 scenarios; 41 min on this 2-core machine with --jobs 1).
  Only navigation and static avoidance changed, and four values here (each says "tuned from
  A to B"); the other rule files are the hand-tuned ones. Shipped as an alternative because
  it is better on held-out worlds nobody tuned or selected on (seed 5000, 400 per family,
  clean success 391 / 380 / 387 / 361 -> 392 / 387 / 388 / 368, obstacle contacts 9 -> 5,
  equipment 0 -> 0; 20 worlds better, 4 worse) and meets every Section 6 goal
  (`fuzzy-diag reproduce --set controller.hierarchy=builtin:diagnostic_robot_tuned`).

rulebases:                         # paths relative to this file
  fault_azimuth: fault_azimuth.yaml            # circular mean; fault_azimuth_literal.yaml is the paper's literal form, not used
  navigation: tuned/navigation.yaml                  # Tables 1, 2
  static_avoidance: tuned/static_avoidance.yaml      # Tables 3, 4
  dynamic_avoidance: dynamic_avoidance.yaml    # Tables 5, 6, 7 (7 designed here)
  necessity: necessity.yaml                    # Table 8
  urgency: urgency.yaml                        # Table 9
  equipment_protection: equipment_protection.yaml   # the last stage of every step (issue 10, our design): inside the protection boundary, facing the equipment, the traction is capped at a brake

switching:
  avoid_threshold: 0.50651             # T_avoid (paper Section 5.1): between the Med (1/3) and High (2/3) necessity centroids  # avoid_threshold tuned from 0.5 to 0.50651 (tune diagnostic_robot)
  moving_speed_threshold_mps: 0.01 # slower than 1 cm/s (a tenth of the robot's speed) counts as static: the paper does not say
  # Hysteresis (issue 10, our design; the paper switches on T_avoid alone). On generated
  # worlds the necessity sat on 0.5 while the robot passed an obstacle and the command
  # flipped between navigation's and avoidance's every step (failure 7).
  # Leave avoidance only below 0.47. Was 0.4 (below the midpoint between Med, 1/3, and
  # T_avoid). Issue 10, third round: static avoidance steers by the obstacle alone and does
  # not see the walls, so every step it keeps after the obstacle is passed can turn the
  # robot into a wall it then stalls at (the largest class of failures left on the tuning
  # worlds); navigation and its protection stage do see them. Tuning seeds 1600, 1700,
  # 1800 (600 worlds per family, generator with the slow walker stopping short), clean
  # success at 0.40 / 0.43 / 0.45 / 0.47 / 0.49: static 545 / 556 / 561 / 564 / 566,
  # moving 545 / 547 / 550 / 555 / 554, mixed 505 / 509 / 519 / 522 / 524; navigation 590
  # throughout; obstacle contacts (mixed) 11 / 11 / 9 / 10 / 8, equipment contacts 0. Mode
  # switches per run (obstacle families) at the 90th / 99th percentile 4 / 9 at 0.40, 5 / 11
  # at 0.47, 6 / 13 at 0.50 (no hysteresis band): 0.47 keeps a band and min_dwell_s keeps
  # the switching to at most one a second (failure 7's test, tests/test_failure_modes.py).
  release_threshold: 0.46852  # release_threshold tuned from 0.47 to 0.46852 (tune diagnostic_robot)
  min_dwell_s: 1.0                 # and not before 1 s in avoidance (20 steps; a full-lock turn of ~12 deg at 0.05 m/s); entering avoidance is never delayed
  # Issue 10, fifth round, our design: the necessity (Table 8) judges a still obstacle by
  # distance, trend and block, as if the robot drove straight, and on the tuning worlds a
  # robot closing on a walker that had stopped in front of it stayed in navigation until
  # 0.22 m from it (necessity 0.33-0.47 at L = 0.7-0.8), where either full-lock turn passed
  # it at 3-5 cm. Now the robot also avoids a still obstacle ahead (|theta_obs| < 90) once
  # the better of its two full-lock turns past it (turn_check below; preprocessing.py
  # swept_turn_clearance_m) would leave less than this. Tuning seeds (600 per family):
  # mixed 545 at 0 (off) / 0.10, 547 at 0.15, 546 at 0.20; static, moving and navigation
  # unchanged; no contact added. Three close passes (1.8-2.9 cm) became 8.8-9.3 cm; one robot
  # that entered avoidance this way stalled boxed between the walker and a wall
  # (mixed-1800-0116). Moving obstacles are left out (the swept check holds the obstacle
  # still): counted with them, the same numbers.
  escape_margin_m: 0.15
  # Issue 10, sixth round, our design: the same for a moving obstacle. Its way out
  # (theta_dodge, moving_obstacles below) already predicts whether carrying straight on at
  # v_max passes it with dodge_clearance_m, but the robot only looked once the necessity
  # (Table 8) reached T_avoid, and walkers coming head-on or crossing were avoided seconds
  # late: by then the robot had moved into their path, where carrying on would hit them
  # and standing still left 1-4 cm (moving-1700-0080, a walker crossing from behind-right
  # at 0.19 m/s: the prediction met it from t = 0, the necessity reached T_avoid at 8.25 s,
  # the walker passed at 0.02 cm; now avoidance begins at 5.8 s, necessity 0.11, and it
  # passes at 18 cm; tests/data/failure_modes/course_a_*). Now the robot also avoids a
  # moving priority obstacle once carrying straight on would pass it within this (0: off):
  # at v_max (the dodge's own prediction) or at the robot's current velocity, whichever
  # passes closer, each only while the obstacle closes on the robot (its centre distance
  # shrinking; one near but drawing away behind is no reason to avoid it). Why both: near
  # a wall or in a turn the robot is slower than v_max, and a walker catching it up from
  # behind or the side looked, at v_max, as if it fell behind (moving-1800-0077: overtaken
  # at 3.6 cm while navigating, necessity 0.33). Tuning seeds (600 per family), clean
  # success moving / mixed with the v_max prediction alone, margin 0 (off) / 0.05 / 0.10 /
  # 0.15 / 0.20: 569 / 572 / 572 / 574 / 573 and 546 / 551 / 551 / 551 / 551, obstacle
  # contacts 10 / 9 / 10 / 10 / 10; with the current-velocity prediction too, at 0.10:
  # 575 / 552, contacts 8. Navigation and static unchanged throughout. 0.10 is
  # dodge_clearance_m, the clearance the dodge itself asks of carrying on, so entering
  # avoidance and the dodge's "carry on" agree; at 0.10, 12 worlds became clean and none
  # got worse (0.15's two more with the v_max prediction alone, both head-on moving worlds,
  # are within the noise of these counts). Only the priority obstacle is judged so:
  # letting a moving obstacle the prediction meets take priority over a more urgent one
  # that does not itself call for avoidance changed 2 worlds, one each way
  # (mixed-1700-0153 cleaner, mixed-1600-0068 passed at 4.97 cm); not kept.
  course_margin_m: 0.10

moving_obstacles:
  # Issue 10, our design. The paper's block angle (Table 8) asks whether the obstacle lies
  # toward the fault; a moving obstacle crossing the robot's path from the side is then
  # NoBlock, necessity stays Med and the robot drove on into its path (failure 5). For a
  # moving obstacle "block" is here whether its motion relative to the robot is a
  # collision course: wrap(trend + 180), 0 = straight at the robot (preprocessing.py).
  block: collision_course          # or fault_direction (the paper's, for every obstacle)
  # Trend, block and dodge judge the obstacle's motion relative to the robot's INTENDED
  # motion (its heading at v_max), not its velocity now (the paper's v_rel). Why: a robot
  # braking behind a slow obstacle matched its speed, the relative velocity shrank to
  # nothing, its direction (trend) turned at random and the mode flipped between
  # avoidance and navigation every few steps (57 switches in one generated world). "Will
  # it hit me if I carry on" is the question; for a still obstacle it is exactly the
  # paper's static trend wrap(180 - theta_obs). R_safe_dyn keeps the paper's v_rel.
  relative_to: intended_motion     # or current_motion
  # The way out of a moving obstacle's path (theta_dodge, dynamic_avoidance.yaml): move
  # perpendicular to its relative motion, to the side of its path the robot is on. Within
  # 0.10 m of that path either side is as short and the side is chosen: away from
  # equipment when the protection boundary is within 0.45 m (the Near set), else the side
  # that keeps the robot moving forward, else the fault's side, else left; once chosen it
  # is kept until the robot is back in navigation (chosen afresh every step it flipped
  # with the robot's heading, and the steering with it).
  # Carry on, or stop? Each gives the obstacle a straight path relative to the robot;
  # predicted over the next 10 s (the robot holding its heading, at v_max or standing) the
  # least gap between footprint and obstacle decides: carry on if that keeps 0.10 m (the
  # 5 cm goal and 5 cm for the turn and the sensing), else stop if that does (the way out
  # is behind: brake and let it pass), or if standing would not be touched at all and
  # leaves more than carrying on; else carry on and get out of its path (a robot that
  # stopped where standing still was a predicted contact was hit standing). A robot carrying on
  # beside an obstacle that crossed from the side as fast as the robot advanced was hit;
  # one turning toward the side an obstacle was crossing to was hit (generated worlds).
  # Issue 10, moving-obstacle tuning worlds (seeds 1000-1001): a way out that moves the
  # robot toward equipment nearer than 0.45 m (dodge_wall_near_m) becomes "carry straight
  # on" if that keeps 0.10 m, else "stand" if that keeps more (preprocessing.py
  # dodge_clear_of_equipment_deg): robots beside a wall were sent into it by the geometric
  # way out and stalled at the protection boundary facing the equipment.
  dodge_clearance_m: 0.076217  # dodge_clearance_m tuned from 0.1 to 0.076217 (tune diagnostic_robot)
  dodge_horizon_s: 10.0
  dodge_tie_m: 0.10
  dodge_wall_near_m: 0.45

safety_boundary:
  # R_safe_sta = v_max^2 / (2 a_max) + v_max * t_delay + eps_sensor
  #            = 0.10 m + 0.05 m + 0.35 m = 0.50 m  (d_obs measured as clearance)
  # R_safe_dyn = R_safe_sta + k * v_rel^2 / (2 a_max); head-on at 0.1 + 0.07 m/s (moving-1):
  #            = 0.50 + 2 * 0.0289 / 0.1 = 1.08 m.
  # Issue 5 tuning (scenarios/paper/): a_max 0.1 -> 0.05 and sensor_error 0.30 -> 0.35,
  # i.e. R_safe_sta 0.40 -> 0.50 m and the dynamic term doubled. Why: static-2 (obstacle
  # dead ahead 1.5 m up, equipment 0.5 m to the left) hit the obstacle with 0.40 m, the
  # right turn began too late; moving-1 (head-on) needs the earlier dynamic trigger.
  # (The paper's k term is not dimensionally a
  #            length: with k in s the sum has m and m*s; we use the numbers as the paper
  #            does, in SI units.)
  v_max_mps: 0.1        # the configured top speed = the desired 0.1 m/s of every paper test (P6 cruise)
  a_max_mps2: 0.05      # was 0.1 (P6); issue 5: halved so that R_safe_dyn grows faster with v_rel (earlier dynamic trigger, moving-1) and R_safe_sta gains 0.05 m; the braking the rules rely on near obstacles is the 1 s drag (0.05-0.1 m/s^2 at cruise) plus light N levels
  t_delay_s: 0.5        # perception + decision + actuation: ~0.1 s sensing, control step, and the steering servo (90 deg/s) reaching 20 deg in ~0.25 s
  sensor_error_m: 0.31104  # was 0.30; ~0.05 m vision range error plus 0.30 m manoeuvring margin (see notes): a tuning value, not a sensor datum (issue 5: static-2)  # sensor_error_m tuned from 0.35 to 0.31104 (tune diagnostic_robot)
  k_s: 2.0              # paper Section 4.2.1: k = 2 s
  distance: clearance   # footprint (429 x 190 mm rectangle) to obstacle surface; the paper's results quote clearances, its formula uses centres, which with a 0.2 m obstacle would breach only after contact for R_safe < 0.42 m

equipment:
  protection_margin_m: 0.3   # paper Section 3.3.1 (2): the protection boundary is 0.3 m in front of the equipment
  # theta_boundary in a corner (issue 10, our design): the paper's bearing of the single
  # nearest equipment point jumps by 90 deg on a corner's bisector, and a robot turning
  # away from "the" wall there turned toward the other one and was trapped (generated
  # worlds). Each wall's direction is weighted by exp(-(d - d_min) / 0.15 m): on the
  # bisector theta_boundary points into the corner; a wall 0.45 m farther than the
  # nearest weighs 5 %. 0 gives the paper's definition.
  bearing_blend_m: 0.15

turn_check:
  # Issue 10, our design: a full-lock turn toward the side the avoided still obstacle is on,
  # looked at before static avoidance may take it (static_avoidance.yaml, input
  # turn_clearance; preprocessing.py swept_turn_clearance_m). The paper's rules judge an
  # obstacle by bearing and distance, as if the robot drove straight; a car-like robot sweeps
  # an arc, and whether a turn toward an obstacle beside it clears it depends on where the
  # obstacle lies relative to the turning centre. The robot's own kinematics (robocar-1-10,
  # scenarios/robot.py): a controller for another robot sets its own.
  turning_radius_m: 0.5            # rear-axle radius at full lock (robocar-1-10 min_turning_radius_m)
  rear_axle_behind_centre_m: 0.125 # half the 0.25 m wheelbase: the footprint centre is at mid-wheelbase
  max_turn_deg: 60                 # how far to look ahead: see static_avoidance.yaml (turn_clearance)
  step_deg: 2                      # every 2 deg of heading (the front corner moves about 2.5 cm between looks)

notes: >-
  Why R_safe_sta = 0.40 m: turning at the avoidance level L3 = 20 deg (R = 0.69 m at the
  rear axle) the robot's outer front corner sweeps a circle of about 0.86 m, so a
  0.2 m-radius obstacle dead ahead is cleared only if avoidance starts with about 0.26 m
  between bumper and obstacle even with full steering at once; the steering then falls to
  L2, L1 as the obstacle moves aside. With 0.25 m (sensor margin 0.15 m) the robot hit the
  obstacle in the static scenario with the fault straight behind it (avoidance starts at
  L = d / R_safe of about 1.1, necessity crossing 0.5); with 0.40 m it passes at 0.10 m
  (the paper reports 0.12 m). All four parameters are first choices, to be tuned against
  the scenarios.
