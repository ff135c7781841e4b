"""Kinematics of the bicycle model (paper Sec. 3.1) and the actuator limits."""

import math
from dataclasses import replace

import numpy as np
import pytest

from fuzzy_diag.scenarios.robot import PROFILES, Command, Robot, RobotState, get_profile

P = PROFILES["robocar-1-10"]


def drive(robot, command, seconds, dt=0.05):
    states = []
    for _ in range(int(round(seconds / dt))):
        states.append(robot.step(command, dt))
    return states


def fitted_circle(xs, ys):
    """Least-squares circle through points: (cx, cy, r)."""
    a = np.column_stack([xs, ys, np.ones_like(xs)])
    b = xs**2 + ys**2
    c = np.linalg.lstsq(a, b, rcond=None)[0]
    cx, cy = c[0] / 2, c[1] / 2
    return cx, cy, math.sqrt(c[2] + cx**2 + cy**2)


def test_profile_matches_table_10():
    assert (P.length_m, P.width_m, P.wheelbase_m) == (0.429, 0.190, 0.250)
    assert P.min_turning_radius_m == 0.5 and P.max_speed_mps == 2.78 and P.mass_kg == 2.2
    assert math.degrees(P.max_steering_rad) == pytest.approx(26.565, abs=1e-3)  # atan(0.25/0.5)


def test_unknown_profile_names_the_known_ones():
    with pytest.raises(KeyError, match="robocar-1-10"):
        get_profile("robocar")


@pytest.mark.parametrize("side", [+1, -1])
def test_full_lock_traces_the_minimum_turning_radius(side):
    robot = Robot(P, RobotState(0.0, 0.0, 0.0, 0.1, 0.0))
    # command far beyond the lock: the robot must clip it to atan(l / R_min)
    states = drive(robot, Command(0.1, side * math.radians(60)), 60.0)
    settled = states[200:]  # wheels at lock and speed settled
    xs = np.array([s.x for s in settled])
    ys = np.array([s.y for s in settled])
    cx, cy, r = fitted_circle(xs, ys)
    assert r == pytest.approx(0.5, abs=1e-3)  # rear axle: R_min of Table 10
    spread = np.hypot(xs - cx, ys - cy)
    assert spread.max() - spread.min() < 2e-3  # a circle, not a spiral
    # turning left (+) means counter-clockwise: the centre is on the robot's left
    assert settled[-1].steering == pytest.approx(side * math.atan(0.25 / 0.5))
    s = settled[0]
    left_normal = (-math.sin(s.heading), math.cos(s.heading))
    assert side * ((cx - s.x) * left_normal[0] + (cy - s.y) * left_normal[1]) > 0.45


def test_body_centre_circles_wider_than_rear_axle_at_full_lock():
    robot = Robot(P, RobotState(0.0, 0.0, 0.0, 0.1, P.max_steering_rad))
    centres = []
    for _ in range(800):
        robot.step(Command(0.1, P.max_steering_rad), 0.05)
        centres.append(robot.centre())
    xs, ys = np.array(centres).T
    assert fitted_circle(xs, ys)[2] == pytest.approx(math.hypot(0.5, 0.125), abs=1e-3)


def test_steering_turns_at_the_rate_limit_then_holds():
    robot = Robot(P, RobotState(0.0, 0.0, 0.0, 0.0, 0.0))
    target = math.radians(20)
    robot.step(Command(0.0, target), 0.1)
    assert robot.state.steering == pytest.approx(P.max_steering_rate_radps * 0.1)
    robot.step(Command(0.0, target), 1.0)
    assert robot.state.steering == pytest.approx(target)


def test_constant_traction_settles_at_a_times_tau():
    robot = Robot(P, RobotState(0.0, 0.0, math.pi / 2, 0.0, 0.0))
    drive(robot, Command(0.1, 0.0), 3.0)
    assert robot.state.speed == pytest.approx(0.1 * (1 - math.exp(-3.0)), rel=1e-9)
    # distance = ∫ 0.1 (1 − e^{−t}) dt over 3 s, straight up the y axis
    assert robot.state.y == pytest.approx(0.1 * (3.0 - (1 - math.exp(-3.0))), abs=1e-6)
    assert robot.state.x == pytest.approx(0.0, abs=1e-12)


def test_braking_stops_without_reversing():
    robot = Robot(P, RobotState(0.0, 0.0, 0.0, 0.1, 0.0))
    positions = [s.x for s in drive(robot, Command(-0.2, 0.0), 5.0)]
    assert robot.state.speed == 0.0
    assert all(b >= a for a, b in zip(positions, positions[1:]))
    # v̇ = −0.2 − v: stops when v = 0 at t* = ln(1 + 0.1/0.2); distance = 0.2 t* − 0.1 + ... exact:
    t_stop = math.log(1 + 0.1 / 0.2)
    exact = -0.2 * t_stop + (0.1 + 0.2) * (1 - math.exp(-t_stop))
    assert positions[-1] == pytest.approx(exact, abs=1e-6)


def test_acceleration_and_speed_limits():
    robot = Robot(P, RobotState(0.0, 0.0, 0.0, 0.0, 0.0))
    assert robot.limit(Command(50.0, 0.0)).acceleration == P.max_acceleration_mps2
    assert robot.limit(Command(-50.0, 0.0)).acceleration == -P.max_braking_mps2
    # with enough thrust (a·τ above v_max) the speed is held at v_max, not beyond
    strong = Robot(replace(P, max_acceleration_mps2=10.0), RobotState(0.0, 0.0, 0.0, 2.5, 0.0))
    strong.step(Command(10.0, 0.0), 1.0)
    assert strong.state.speed == pytest.approx(P.max_speed_mps)


def test_one_long_step_matches_many_short_ones():
    """Sub-stepped integration: the result does not depend on the control step."""
    start = RobotState(0.3, -0.2, 0.4, 0.05, 0.0)
    coarse, fine = Robot(P, start), Robot(P, start)
    command = Command(0.08, math.radians(-15))
    coarse.step(command, 2.0)
    for _ in range(400):
        fine.step(command, 0.005)
    assert coarse.state.x == pytest.approx(fine.state.x, abs=1e-6)
    assert coarse.state.y == pytest.approx(fine.state.y, abs=1e-6)
    assert coarse.state.heading == pytest.approx(fine.state.heading, abs=1e-6)


def test_start_pose_is_the_footprint_centre():
    robot = Robot.at_centre(P, 1.5, 0.0, math.pi / 2)
    assert robot.centre() == pytest.approx((1.5, 0.0))
    assert robot.state.y == pytest.approx(-0.125)  # rear axle half a wheelbase behind
    assert robot.front_centre() == pytest.approx((1.5, 0.2145))
    corners = robot.footprint().corners()
    assert corners[:, 0].min() == pytest.approx(1.5 - 0.095)
    assert corners[:, 1].max() == pytest.approx(0.2145)
