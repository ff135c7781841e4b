"""Each preprocessing formula (paper Secs. 3.3, 4.1, 4.2, 5; docs/controller-contract.md)."""

import math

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
