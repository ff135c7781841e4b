"""Each preprocessing formula (paper Secs. 3.3, 4.1, 4.2, 5; docs/controller-contract.md)."""

import math

import numpy as np
import pytest

from fuzzy_diag.scenarios import preprocessing as pre

UP = math.pi / 2  # robot heading +y


@pytest.mark.parametrize("angle, wrapped", [(0, 0), (190, -170), (-190, 170), (180, -180), (-180, -180),
                                            (540, -180), (359, -1), (720.5, 0.5)])
def test_wrap_deg(angle, wrapped):
    assert pre.wrap_deg(angle) == pytest.approx(wrapped)


@pytest.mark.parametrize("target, bearing", [((0, 1), 0), ((-1, 0), 90), ((1, 0), -90), ((-1, 1), 45),
                                             ((1, -1), -135), ((0, -1), -180)])
def test_bearing_is_robot_frame_positive_left(target, bearing):
    assert pre.bearing_to_deg((0.0, 0.0), UP, target) == pytest.approx(bearing)


def test_bearing_from_an_offset_position_and_heading():
    # robot at (2, 1) facing +x; a point at (2, 3) is straight to its left
    assert pre.bearing_to_deg((2.0, 1.0), 0.0, (2.0, 3.0)) == pytest.approx(90)


@pytest.mark.parametrize("velocity, direction", [((0, -0.1), -180), ((0.1, 0), -90), ((-0.1, 0), 90),
                                                 ((0, 0.3), 0)])
def test_velocity_direction_in_robot_frame(velocity, direction):
    assert pre.velocity_direction_deg(velocity, UP) == pytest.approx(direction)


@pytest.mark.parametrize("fault, boundary, delta", [(10, 30, 20), (170, -170, 20), (-90, 90, 180), (0, 0, 0)])
def test_delta_theta_is_the_unsigned_wrapped_difference(fault, boundary, delta):
    assert pre.delta_theta_deg(fault, boundary) == pytest.approx(delta)


def test_static_safety_radius_adds_stop_delay_and_sensor_error():
    # d_stop = 0.1²/(2·0.2) = 0.025, d_delay = 0.1·0.5 = 0.05, ε = 0.05
    assert pre.stopping_distance_m(0.1, 0.2) == pytest.approx(0.025)
    assert pre.delay_distance_m(0.1, 0.5) == pytest.approx(0.05)
    assert pre.static_safety_radius_m(0.1, 0.2, 0.5, 0.05) == pytest.approx(0.125)


def test_dynamic_safety_radius_grows_with_relative_speed():
    v_rel = pre.relative_speed_mps((-0.1, 0.0), (0.1, 0.0))
    assert v_rel == pytest.approx(0.2)
    # 0.125 + 2 s · 0.2² / (2 · 0.2) = 0.325
    assert pre.dynamic_safety_radius_m(0.125, 2.0, v_rel, 0.2) == pytest.approx(0.325)
    assert pre.dynamic_safety_radius_m(0.125, 2.0, 0.0, 0.2) == pytest.approx(0.125)


def test_relative_speed_is_of_the_vector_difference():
    # same speed, perpendicular directions: |v_rel| = √2 · 0.1, not 0
    assert pre.relative_speed_mps((0.1, 0.0), (0.0, 0.1)) == pytest.approx(math.sqrt(2) * 0.1)


def test_breached_level_is_distance_over_radius_and_never_negative():
    assert pre.breached_level(0.1, 0.2) == pytest.approx(0.5)
    assert pre.breached_level(0.3, 0.2) == pytest.approx(1.5)
    assert pre.breached_level(-0.01, 0.2) == 0.0


@pytest.mark.parametrize("fault, obs, block", [(0, 0, 0), (30, -20, 50), (170, -170, -20), (-170, 170, 20)])
def test_block_angle(fault, obs, block):
    assert pre.block_angle_deg(fault, obs) == pytest.approx(block)


def _dynamic_trend(robot_velocity, obstacle_at, obstacle_velocity):
    """The full dynamic chain for a robot at the origin facing +y."""
    theta_obs = pre.bearing_to_deg((0.0, 0.0), UP, obstacle_at)
    rel = (obstacle_velocity[0] - robot_velocity[0], obstacle_velocity[1] - robot_velocity[1])
    return pre.dynamic_trend_deg(pre.velocity_direction_deg(rel, UP), theta_obs)


def test_dynamic_trend_of_a_head_on_obstacle_is_approach_at_180():
    trend = _dynamic_trend((0.0, 0.1), (0.0, 1.0), (0.0, -0.1))
    assert abs(trend) == pytest.approx(180)


def test_dynamic_trend_of_an_obstacle_running_away_is_recede_at_0():
    assert _dynamic_trend((0.0, 0.1), (0.0, 1.0), (0.0, 0.3)) == pytest.approx(0)
    # behind the robot and dropping back further
    assert _dynamic_trend((0.0, 0.1), (0.0, -1.0), (0.0, -0.1)) == pytest.approx(0)


def test_dynamic_trend_of_an_obstacle_closing_from_the_left_is_approach():
    # at the robot's left, moving right (toward it)
    assert abs(_dynamic_trend((0.0, 0.0), (-1.0, 0.0), (0.1, 0.0))) == pytest.approx(180)


@pytest.mark.parametrize("theta_obs, trend", [(0, -180), (180, 0), (-180, 0), (30, 150), (-30, -150), (90, 90)])
def test_static_trend(theta_obs, trend):
    assert pre.static_trend_deg(theta_obs) == pytest.approx(trend)


@pytest.mark.parametrize("at", [(0.0, 1.0), (0.7, 0.7), (-1.0, 0.2), (0.3, -1.0)])
def test_static_trend_is_the_dynamic_trend_of_a_still_obstacle(at):
    """The paper's reading: a still obstacle moves backwards relative to a forward-moving robot."""
    static = pre.static_trend_deg(pre.bearing_to_deg((0.0, 0.0), UP, at))
    dynamic = _dynamic_trend((0.0, 0.1), at, (0.0, 0.0))
    assert pre.wrap_deg(static - dynamic) == pytest.approx(0, abs=1e-9)


# -- issue 10: the equipment's bearing in a corner, moving obstacles' collision course and way out
def test_equipment_bearing_is_the_nearest_wall_away_from_corners():
    assert pre.equipment_bearing_deg([(0.5, 90.0), (2.0, 0.0)], 0.15) == pytest.approx(90.0, abs=0.1)
    assert pre.equipment_bearing_deg([(0.5, 90.0), (2.0, 0.0)], 0.0) == 90.0   # 0: the paper's single nearest point


def test_equipment_bearing_points_into_a_corner_on_its_bisector():
    """Two walls equally near: the bearing is between them, not a jump from one to the other."""
    assert pre.equipment_bearing_deg([(0.6, 90.0), (0.6, 0.0)], 0.15) == pytest.approx(45.0)
    # and it moves continuously as one wall comes nearer
    bearings = [pre.equipment_bearing_deg([(0.6, 90.0), (0.6 + d, 0.0)], 0.15) for d in np.linspace(-0.3, 0.3, 61)]
    assert np.all(np.abs(np.diff(bearings)) < 3.0) and bearings[0] < 10 and bearings[-1] > 80  # 0.3 m apart: ~the nearest


def test_collision_course_is_zero_for_an_obstacle_coming_straight_at_the_robot():
    head_on = _dynamic_trend((0.0, 0.1), (0.0, 1.0), (0.0, -0.1))
    assert pre.collision_course_deg(head_on) == pytest.approx(0.0, abs=1e-9)
    assert abs(pre.collision_course_deg(_dynamic_trend((0.0, 0.1), (0.0, 1.0), (0.0, 0.3)))) == pytest.approx(180.0)


def _clearance(obstacle_xy, v_rel, heading=UP, radius=0.15):
    return pre.predicted_clearance_m((-obstacle_xy[0], -obstacle_xy[1]), v_rel, heading, radius, (0.429, 0.19), 10.0)


def test_predicted_clearance_of_a_head_on_obstacle_is_a_contact():
    assert _clearance((0.0, 1.0), (0.0, -0.2)) < 0.0


def test_predicted_clearance_of_a_passing_obstacle_is_its_miss_less_the_half_width():
    # moving straight down past the robot, 0.5 m to its right: misses the 0.095 m half-width by 0.5 - 0.095 - r
    assert _clearance((0.5, 1.0), (0.0, -0.2)) == pytest.approx(0.5 - 0.095 - 0.15, abs=1e-9)


def test_predicted_clearance_of_a_receding_obstacle_is_its_gap_now():
    now = pre.predicted_clearance_m((0.0, -1.0), (0.0, 0.2), UP, 0.15, (0.429, 0.19), 10.0)
    assert now == pytest.approx(1.0 - 0.2145 - 0.15, abs=1e-9)


def _dodge(robot_minus_obstacle, v_obs, go_clear, stop_clear, *, theta_fault=0.0, theta_boundary=180.0,
           wall_near=False, committed=None):
    intended = (0.0, 0.1)   # the robot faces +y (UP) at v_max
    return pre.dodge_direction_deg(robot_minus_obstacle, v_obs, intended, UP, clearance_go_m=go_clear,
                                   clearance_stop_m=stop_clear, needed_m=0.10, tie_m=0.10, theta_fault_deg=theta_fault,
                                   theta_boundary_deg=theta_boundary, wall_near=wall_near, committed=committed)


def test_dodge_brakes_for_an_obstacle_that_crosses_in_front_when_carrying_on_would_meet_it():
    # obstacle 1 m ahead-right moving left across the robot's path; carrying on: contact, stopping: clear
    dodge, _ = _dodge((-0.5, -1.0), (-0.2, 0.0), go_clear=-0.1, stop_clear=0.5)
    assert abs(dodge) > 90.0           # the way out is behind: brake (failure mode 5's opposite case)


def test_dodge_keeps_going_when_standing_would_be_hit():
    """Failure mode 5: standing in a crossing obstacle's path is never the way out."""
    dodge, _ = _dodge((-1.0, 0.0), (-0.2, 0.0), go_clear=0.02, stop_clear=-0.2)   # from the right, moving left
    assert abs(dodge) <= 90.0


def test_dodge_head_on_ties_go_left_or_away_from_near_equipment():
    left, _ = _dodge((0.0, -1.0), (0.0, -0.1), go_clear=-0.3, stop_clear=-0.3)
    assert left == pytest.approx(90.0)                         # the paper's head-on choice: left (Section 6.3)
    right, _ = _dodge((0.0, -1.0), (0.0, -0.1), go_clear=-0.3, stop_clear=-0.3, theta_boundary=80.0, wall_near=True)
    assert right == pytest.approx(-90.0)                       # equipment on the left: right
    faulty, _ = _dodge((0.0, -1.0), (0.0, -0.1), go_clear=-0.3, stop_clear=-0.3, theta_fault=-30.0)
    assert faulty == pytest.approx(-90.0)                      # the fault on the right: right


def test_dodge_keeps_a_tie_once_decided():
    """Decided again every step, a tie flipped with the robot's heading (failure mode 7)."""
    first, side = _dodge((0.0, -1.0), (0.0, -0.1), go_clear=-0.3, stop_clear=-0.3)
    again, _ = _dodge((0.0, -1.0), (0.0, -0.1), go_clear=-0.3, stop_clear=-0.3, theta_fault=-30.0, committed=side)
    assert again == pytest.approx(first)


def test_dodge_goes_to_the_robots_own_side_of_an_overtaking_obstacles_path():
    """Failure mode 6: an obstacle overtaking from behind-left: the way out is to the right."""
    dodge, _ = _dodge((0.4, 1.0), (0.0, 0.2), go_clear=-0.1, stop_clear=-0.1)   # obstacle 0.4 m left, 1 m behind
    assert -135.0 < dodge < -45.0


# -- static_pass_side (issue 10: which side of a still obstacle to pass) --------------------
ROBOT = {"half_width_m": 0.095, "half_length_m": 0.2145, "protection_margin_m": 0.3}


def pass_side(theta_obs, theta_fault, distance=1.0, radius=0.2, walls=()):
    return pre.static_pass_side(theta_obs, theta_fault, distance, radius, list(walls), **ROBOT)


def test_pass_side_is_away_from_an_off_axis_obstacle_without_walls():
    assert pass_side(10.0, 40.0) == -1      # obstacle left: pass on its right, even with the fault beyond it
    assert pass_side(-10.0, -40.0) == 1


def test_pass_side_dead_ahead_goes_to_the_faults_side_left_on_a_tie():
    assert pass_side(2.0, 30.0) == 1
    assert pass_side(-2.0, -30.0) == -1
    assert pass_side(0.0, 0.0) == 1         # the paper's head-on tie (Section 6.3)


def test_pass_side_does_not_flip_as_the_robot_turns():
    """Turning shifts theta_obs and theta_fault alike: the fault's side of the obstacle stays."""
    for turn in np.linspace(-4.0, 4.0, 17):
        assert pass_side(-1.0 - turn, 2.0 - turn) == 1


def wall_beside(gap, theta_obs, distance=1.0, radius=0.2, bearing=90.0):
    """An equipment wall at ``bearing`` whose line lies ``gap`` beyond the obstacle's surface."""
    return (gap + radius + distance * math.cos(math.radians(theta_obs - bearing)), bearing)


def test_pass_side_avoids_the_gap_to_a_wall_too_narrow_to_pass():
    """Failure mode 4: an obstacle slightly right with the fault behind it, a wall on the left
    0.35 m beyond it (less than margin + w/2 + 5 cm = 0.445 m): pass on its right."""
    assert pass_side(-8.0, -5.0, walls=[wall_beside(0.35, -8.0)]) == -1
    assert pass_side(-8.0, -5.0, walls=[wall_beside(0.60, -8.0)]) == 1     # wide enough: the natural side


def test_a_gap_with_no_room_to_steer_counts_as_closed():
    """0.50 m fits the robot passing parallel (0.445 m) but leaves it under PASS_GAP_SLACK_M
    (0.10 m) to steer, so it is closed; 0.545 m and more is open."""
    needed = ROBOT["protection_margin_m"] + ROBOT["half_width_m"] + pre.PASS_CLEARANCE_M + pre.PASS_GAP_SLACK_M
    assert pre.PASS_GAP_SLACK_M > 0.0
    assert pass_side(-8.0, -5.0, walls=[wall_beside(0.50, -8.0)]) == -1
    assert pass_side(-8.0, -5.0, walls=[wall_beside(needed - 0.005, -8.0)]) == -1
    assert pass_side(-8.0, -5.0, walls=[wall_beside(needed + 0.005, -8.0)]) == 1
    assert pass_side(-8.0, -5.0, walls=[wall_beside(0.35, -8.0), wall_beside(0.35, -8.0, bearing=-90.0)]) == 1


def test_pass_side_does_not_cross_an_obstacles_front_it_cannot_turn_past():
    """The open side across a near obstacle's front is not taken when the turn cannot clear it."""
    assert pass_side(-35.0, -30.0, distance=0.6, walls=[wall_beside(0.1, -35.0, 0.6)]) == 1    # near: natural
    assert pass_side(-35.0, -30.0, distance=2.0, walls=[wall_beside(0.1, -35.0, 2.0)]) == -1   # far: it can cross


def test_pass_side_heads_to_a_fault_clear_of_the_obstacle_whatever_lies_beyond():
    """static-3: the fault's direction misses the obstacle by more than its half-width and a
    margin on the natural side: go that way, even though the wall closes the gap beyond."""
    wall = wall_beside(0.31, -4.0, 0.94, bearing=83.0)
    assert pass_side(-4.0, 33.5, distance=0.94, walls=[wall]) == 1
    assert pass_side(-4.0, 15.0, distance=0.94, walls=[wall]) == -1   # fault behind the pillar: not through the gap


def test_a_way_out_into_near_equipment_becomes_carry_on_or_stand():
    kw = dict(needed_m=0.10)
    wall_left = 90.0
    assert pre.dodge_clear_of_equipment_deg(100.0, wall_left, True, clearance_go_m=0.2, clearance_stop_m=0.0, **kw) == 0.0
    assert pre.dodge_clear_of_equipment_deg(100.0, wall_left, True, clearance_go_m=0.0, clearance_stop_m=0.05, **kw) == 180.0
    assert pre.dodge_clear_of_equipment_deg(100.0, wall_left, True, clearance_go_m=0.05, clearance_stop_m=0.0, **kw) == 100.0
    # away from the wall, a braking way out, or the wall not near: unchanged
    assert pre.dodge_clear_of_equipment_deg(-60.0, wall_left, True, clearance_go_m=0.2, clearance_stop_m=0.0, **kw) == -60.0
    assert pre.dodge_clear_of_equipment_deg(130.0, wall_left, True, clearance_go_m=0.2, clearance_stop_m=0.0, **kw) == 130.0
    assert pre.dodge_clear_of_equipment_deg(100.0, wall_left, False, clearance_go_m=0.2, clearance_stop_m=0.0, **kw) == 100.0


# -- swept_turn_clearance_m (issue 10, fifth round: the full-lock turn past a still obstacle) --
def _swept(obstacle_xy, side, radius=0.15, heading=0.0, max_turn_deg=60.0):
    """The footprint centred at the origin; ``obstacle_xy`` in the world."""
    samples = pre.turn_samples(max_turn_deg, 2.0)
    return pre.swept_turn_clearance_m((-obstacle_xy[0], -obstacle_xy[1]), heading, radius, (0.429, 0.19), side,
                                      0.5, 0.125, samples)


def _driven_clearance(obstacle_xy, side, radius=0.15, heading=0.0, max_turn_deg=60.0):
    """The same turn driven on the robot model (scenarios/robot.py), wheels at the lock from the
    start: the least footprint-obstacle clearance until the heading has changed by max_turn_deg."""
    from fuzzy_diag.scenarios import geometry
    from fuzzy_diag.scenarios.robot import PROFILES, Command, Robot, RobotState

    profile = PROFILES["robocar-1-10"]
    lock = side * profile.max_steering_rad
    start = Robot.at_centre(profile, 0.0, 0.0, heading).state
    robot = Robot(profile, RobotState(start.x, start.y, heading, 0.05, lock))
    best = math.inf
    while abs(robot.state.heading - heading) <= math.radians(max_turn_deg):
        best = min(best, geometry.rectangle_circle_clearance(robot.footprint(), *obstacle_xy, radius))
        robot.step(Command(0.05, lock), 0.02)
    return best


@pytest.mark.parametrize("obstacle, side", [((0.0, 0.55), 1), ((0.3, 0.75), 1), ((0.6, 0.0), -1), ((0.45, -0.2), -1),
                                            ((0.2, 0.7), -1), ((0.7, 0.4), 1), ((-0.1, -0.5), -1)])
def test_the_swept_turn_is_the_turn_the_robot_model_drives(obstacle, side):
    """Frames, turning centre and side agree with the simulator: the swept clearance is the
    least clearance of the footprint driven at full lock (2-deg sampling: within 1.5 cm)."""
    for heading in (0.0, 2.0):
        c, s_ = math.cos(heading), math.sin(heading)
        world = (obstacle[0] * c - obstacle[1] * s_, obstacle[0] * s_ + obstacle[1] * c)
        assert _swept(world, side, heading=heading) == pytest.approx(_driven_clearance(world, side, heading=heading),
                                                                     abs=0.015)


def test_a_turn_toward_an_obstacle_clears_it_inside_the_inner_circle_and_meets_it_on_the_path():
    # abeam on the left, 0.2 m from the robot's side: inside the circle the inner side sweeps
    # about the turning centre (0.5 m left of the rear axle), so the turn clears it
    assert _swept((0.0, 0.095 + 0.2 + 0.15), 1) > 0.05
    # where the centre is after 50 deg of the left turn (rear axle on its 0.5 m circle), clear
    # of the footprint at the start: met
    phi = math.radians(50.0)
    rear = (-0.125 + 0.5 * math.sin(phi), 0.5 - 0.5 * math.cos(phi))
    on_path = (rear[0] + 0.125 * math.cos(phi), rear[1] + 0.125 * math.sin(phi))
    assert _swept(on_path, 1) < -0.1
    assert _swept(on_path, -1) > 0.05        # the right turn leaves it (6.8 cm off at the start)
    # mirror images: the same room
    assert _swept((0.2, 0.6), 1) == pytest.approx(_swept((0.2, -0.6), -1), abs=1e-12)


def test_pass_side_tie_goes_to_the_side_whose_full_lock_turn_leaves_more_room():
    args = (2.0, 40.0, 0.5, 0.15, [])   # obstacle 2 deg left (a tie), fault 40 deg left
    assert pre.static_pass_side(*args, **ROBOT) == 1                                      # the fault's side
    assert pre.static_pass_side(*args, **ROBOT, turn_clearance_m=(0.03, 0.09)) == -1      # the right turn clears
    assert pre.static_pass_side(*args, **ROBOT, turn_clearance_m=(0.09, 0.095)) == 1      # within 1 cm: the fault's side
    # off the tie band the natural side stands, whatever the turns
    assert pre.static_pass_side(20.0, 40.0, 0.5, 0.15, [], **ROBOT, turn_clearance_m=(0.2, 0.01)) == -1
