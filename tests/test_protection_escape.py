"""The geometry behind equipment_protection.yaml's HeadOn / Steep split, checked on the robot
model, and the dead end it used to leave (issue 10).

Inside the protection boundary a robot with the equipment HEAD_ON_DEG or less off its heading
is braked; from STEEP_DEG it may creep out at P_ESCAPE while turning hard away. The numbers in
the rule file's notes come from the scripted escape below: the robot's centre on the boundary
of a long straight wall, at rest, wheels straight, commanding a turn away and the creep.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzy_diag.scenarios import geometry
from fuzzy_diag.scenarios.hierarchy import load_hierarchy
from fuzzy_diag.scenarios.robot import Command, Robot, get_profile

ROOT = Path(__file__).resolve().parents[1]
PROTECTION = ROOT / "rulebases" / "equipment_protection.yaml"
HIERARCHY = ROOT / "rulebases" / "diagnostic_robot.yaml"
CLEAN = 0.05   # m, the clean-success clearance

pytestmark = pytest.mark.skipif(not PROTECTION.exists(), reason="needs the source tree's rulebases/")


@pytest.fixture(scope="module")
def protection():
    return fuzzyspec.load(PROTECTION)


@pytest.fixture(scope="module")
def margin_m() -> float:
    return load_hierarchy(HIERARCHY).spec.equipment.protection_margin_m


def escape_clearance(wall_off_heading_deg: float, steering_deg: float, creep: float, margin_m: float,
                     seconds: float = 20.0, dt: float = 0.05) -> float:
    """Least clearance to the wall y = 0 of a robot starting at rest on the protection
    boundary (centre at y = margin) with the wall's foot wall_off_heading_deg to its right,
    turning left (away) at steering_deg and accelerating at creep."""
    robot = Robot.at_centre(get_profile("robocar-1-10"), 0.0, margin_m, math.radians(wall_off_heading_deg - 90.0))
    least = math.inf
    for _ in range(int(seconds / dt)):
        robot.step(Command(acceleration=creep, steering=math.radians(steering_deg)), dt)
        least = min(least, geometry.rectangle_segment_clearance(robot.footprint(), (-20.0, 0.0), (20.0, 0.0)))
    return least


def test_below_head_on_deg_not_even_a_full_lock_escape_is_clean(protection, margin_m):
    c = protection.constants
    assert escape_clearance(c["HEAD_ON_DEG"] - 5.0, c["LOCK_DEG"], c["P_ESCAPE"], margin_m) < CLEAN


def test_from_head_on_deg_a_full_lock_escape_is_clean(protection, margin_m):
    c = protection.constants
    assert escape_clearance(c["HEAD_ON_DEG"], c["LOCK_DEG"], c["P_ESCAPE"], margin_m) >= CLEAN


def test_from_steep_deg_the_least_hard_away_steering_escapes_clean(protection, margin_m):
    """Steep is where the creep is allowed with any steering that counts as hard away
    (HARD_AWAY_DEG and more): there even the least of it keeps 5 cm. (At 46 deg it would not.)"""
    c = protection.constants
    assert escape_clearance(c["STEEP_DEG"], c["HARD_AWAY_DEG"], c["P_ESCAPE"], margin_m) >= CLEAN
    assert escape_clearance(46.0, c["HARD_AWAY_DEG"], c["P_ESCAPE"], margin_m) < CLEAN


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_stopped_robot_turning_hard_away_creeps_out_from_48_5_deg(protection, side):
    """The dead end issue 10 found: the HeadOn-Steep blend's traction is a weighted mean of
    the brake and the creep, <= 0 where HeadOn weighs 1/3 or more; with STEEP_DEG at 55 that
    was everywhere below 51.7 deg, and a robot that stopped there (no reverse gear) never moved
    again. Now a robot on the boundary turning at full lock away may move from 48.5 deg up
    (and never below 45: tests/test_failure_modes.py)."""
    angles = np.linspace(48.5, 75.0, 54)
    n = angles.size
    out = protection.evaluate({
        "d_boundary": np.zeros(n),
        "theta_boundary": side * angles,                       # + = equipment to the left
        "steering_in": np.full(n, -side * protection.constants["LOCK_DEG"]),   # turning away
        "traction_in": np.full(n, 0.1),
        "delta_theta": np.zeros(n),                            # the fault on that equipment: no stage steering
        "theta_fault": side * angles,
        "theta_obs": np.full(n, 180.0),                        # navigation: no obstacle
    })
    assert np.all(out["traction"] > 0.0), angles[out["traction"] <= 0.0]
