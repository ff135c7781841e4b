"""Where a generated world's obstacles go: along the robot's route, in a named encounter.

The *route* is the straight line from the robot's start to the point ROUTE_END_INSET_M
in front of the fault. A static pillar stands near it; a moving obstacle meets the robot
on it in one of four ways (constant velocity from t = 0 until it stops):

* ``crossing``: crosses the route where a robot cruising at 0.1 m/s would be then;
* ``head-on``: comes down the route toward a point beside the start (on a collision
  course with a robot on the route, past one that stands at its start);
* ``overtaking``: comes from behind the start, beside the route, faster than the robot;
* ``slow-ahead``: walks ahead the same way, slower than the robot, drifting off the route,
  and stops SLOW_AHEAD_STOPS_SHORT_M before the route's end (out of the fault's approach).

Each drawing returns the obstacle's world-file entry and the drawn values worth
recording, or a reason (str) when the cell leaves no room for it. Whether the result is
fair is for scenarios/fairness.py to say. Every obstacle stays EDGE_GAP_M inside the
cell (its path is cut short where the cell ends).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

Point = tuple[float, float]
Drawn = tuple[dict[str, Any], dict[str, Any]]   # (world-file entry, notes)

ENCOUNTERS = ("crossing", "head-on", "overtaking", "slow-ahead")
CRUISE_MPS = 0.10               # the robot's cruise speed (docs/controller-contract.md), to time encounters
TURN_RATE_RADPS = 0.2           # its yaw rate at full lock and cruise speed (0.1 / 0.5 m)
ROUTE_END_INSET_M = 0.5         # the route ends this far in front of the fault
EDGE_GAP_M = 0.05               # obstacles keep this far inside the cell and off the walls
# The slow-ahead walker stops this far before the route's end (along the route; the route
# ends 0.5 m in front of the fault), out of the fault's square approach, which a car-like
# robot without a reverse gear makes over its last 0.9 m (navigation.yaml D_APPROACH + the
# 0.3 m protection margin). Walking on to the route's end it parked on that approach (seed
# 1600: 73 of 100 surfaces within 0.35 m of the square-arrival point; seed 1800: 53 of 100
# such worlds not clean, 9 of 100 once it stops short), a blocked goal rather than the
# catch-up-and-pass this encounter is about (issue 10).
SLOW_AHEAD_STOPS_SHORT_M = 0.6
MIN_TRAVEL_M = 0.3              # a "moving" obstacle that can move less than this is redrawn

STATIC_RADIUS_M = (0.10, 0.25)  # the paper's pillar is 0.2 m
STATIC_ALONG = (0.25, 0.75)     # where along the route, as a fraction of its length
STATIC_ACROSS_M = 0.30          # at most this far to either side of it
MOVING_RADIUS_M = (0.10, 0.20)  # the paper's walker is 0.15 m
SPEED_MPS = {                   # 0.05–0.2 m/s (issue 10); overtaking must outrun the robot, slow-ahead not
    "crossing": (0.05, 0.20), "head-on": (0.05, 0.20), "overtaking": (0.13, 0.20), "slow-ahead": (0.05, 0.08),
}


@dataclass(frozen=True)
class Cell:
    width: float
    height: float

    def inside(self, point: Point, radius: float) -> bool:
        """A circle at ``point`` keeps EDGE_GAP_M inside the cell."""
        gap = radius + EDGE_GAP_M
        return gap <= point[0] <= self.width - gap and gap <= point[1] <= self.height - gap

    def room_along(self, point: Point, direction: Point, radius: float, wanted: float) -> float:
        """How far (≤ ``wanted``) a circle at ``point`` can travel along ``direction`` staying inside."""
        gap = radius + EDGE_GAP_M
        limit = wanted
        for p, d, hi in ((point[0], direction[0], self.width - gap), (point[1], direction[1], self.height - gap)):
            if d > 1e-12:
                limit = min(limit, (hi - p) / d)
            elif d < -1e-12:
                limit = min(limit, (gap - p) / d)
        return max(0.0, limit)


@dataclass(frozen=True)
class Route:
    """The straight line from the start to ROUTE_END_INSET_M in front of the fault."""

    start: Point
    end: Point

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    @property
    def along(self) -> Point:
        (x0, y0), (x1, y1) = self.start, self.end
        n = max(self.length, 1e-9)
        return (x1 - x0) / n, (y1 - y0) / n

    def point(self, fraction: float, across: float = 0.0) -> Point:
        """``fraction`` of the way along, ``across`` metres to the left."""
        ux, uy = self.along
        x0, y0 = self.start
        return x0 + fraction * self.length * ux - across * uy, y0 + fraction * self.length * uy + across * ux


def route_to(start: Point, fault: Point, cell: Cell) -> Route:
    """The route toward the fault clamped ROUTE_END_INSET_M into the cell (off its wall)."""
    inset = ROUTE_END_INSET_M
    end = (min(max(fault[0], inset), cell.width - inset), min(max(fault[1], inset), cell.height - inset))
    return Route(start, end)


def draw_static(rng, cell: Cell, route: Route) -> Drawn | str:
    radius = round(float(rng.uniform(*STATIC_RADIUS_M)), 3)
    fraction = float(rng.uniform(*STATIC_ALONG))
    across = float(rng.uniform(-STATIC_ACROSS_M, STATIC_ACROSS_M))
    x, y = route.point(fraction, across)
    if not cell.inside((x, y), radius):
        return "static obstacle off the cell"
    entry = {"radius_m": radius, "position": {"x": round(x, 3), "y": round(y, 3)}}
    return entry, {"along_fraction": round(fraction, 3), "across_m": round(across, 3)}


def draw_moving(rng, cell: Cell, route: Route, kind: str, start_heading_deg: float) -> Drawn | str:
    """One moving obstacle in the encounter ``kind``."""
    radius = round(float(rng.uniform(*MOVING_RADIUS_M)), 3)
    speed = float(rng.uniform(*SPEED_MPS[kind]))
    if kind == "crossing":
        path = _crossing(rng, cell, route, radius, speed, start_heading_deg)
    elif kind == "head-on":
        path = _head_on(rng, route)
    elif kind == "overtaking":
        path = _overtaking(rng, route)
    else:
        path = _slow_ahead(rng, route)
    if isinstance(path, str):
        return path
    start, direction, travel, notes = path
    if not cell.inside(start, radius):
        return f"moving obstacle ({kind}) starts off the cell"
    travel = cell.room_along(start, direction, radius, travel)
    if travel < MIN_TRAVEL_M:
        return f"moving obstacle ({kind}): under {MIN_TRAVEL_M:g} m of room to move"
    entry = {"radius_m": radius, "position": {"x": round(start[0], 3), "y": round(start[1], 3)},
             "motion": {"velocity_mps": {"x": round(speed * direction[0], 4), "y": round(speed * direction[1], 4)},
                        "start_s": 0.0, "stop_s": round(travel / speed, 1)}}
    return entry, {"kind": kind, "speed_mps": round(speed, 4), "travel_m": round(travel, 3), **notes}


Path = tuple[Point, Point, float, dict[str, Any]]   # start, unit direction, wanted travel, notes


def _crossing(rng, cell: Cell, route: Route, radius: float, speed: float, heading_deg: float) -> Path | str:
    """Across the route 30–70 % of the way along, timed to meet a robot cruising there (± 30 %)."""
    fraction = float(rng.uniform(0.3, 0.7))
    side = _side(rng)
    direction = _rotate(route.along, -side * (90.0 + float(rng.uniform(-30.0, 30.0))))  # from `side` to the other
    meet = route.point(fraction)
    turn = abs(_wrap_deg(math.degrees(math.atan2(route.along[1], route.along[0])) - heading_deg))
    robot_time = fraction * route.length / CRUISE_MPS + math.radians(turn) / TURN_RATE_RADPS
    before = cell.room_along(meet, (-direction[0], -direction[1]), radius,
                             speed * robot_time * float(rng.uniform(0.7, 1.3)))
    if before < 0.5:
        return "moving obstacle: no room to cross"
    start = (meet[0] - before * direction[0], meet[1] - before * direction[1])
    travel = before + cell.room_along(meet, direction, radius, float(rng.uniform(0.5, 1.5)))
    return start, direction, travel, {"along_fraction": round(fraction, 3), "from_side": _side_name(side)}


def _head_on(rng, route: Route) -> Path | str:
    """From 60–100 % of the way along toward 0.35–0.6 m beside the start, and 0.3–1 m past it."""
    fraction = float(rng.uniform(0.6, 1.0))
    start = route.point(fraction, float(rng.uniform(-0.1, 0.1)))
    side = _side(rng)
    aim = route.point(0.0, side * float(rng.uniform(0.35, 0.6)))
    gap = math.dist(start, aim)
    if gap < 0.5:
        return "moving obstacle (head-on): route too short"
    direction = ((aim[0] - start[0]) / gap, (aim[1] - start[1]) / gap)
    travel = gap + float(rng.uniform(0.3, 1.0))
    return start, direction, travel, {"along_fraction": round(fraction, 3), "passes_start_on": _side_name(side)}


def _overtaking(rng, route: Route) -> Path:
    """From 0.5–1.2 m behind the start, 0.3–0.5 m to one side, along the route (± 5°)."""
    behind = float(rng.uniform(0.5, 1.2))
    side = _side(rng)
    start = route.point(-behind / max(route.length, 1e-9), side * float(rng.uniform(0.30, 0.50)))
    direction = _rotate(route.along, float(rng.uniform(-5.0, 5.0)))
    travel = behind + float(rng.uniform(0.6, 0.9)) * route.length
    return start, direction, travel, {"behind_m": round(behind, 3), "passes_on": _side_name(side)}


def _slow_ahead(rng, route: Route) -> Path:
    """From 15–35 % of the way along, the same way, drifting 5–15° off the route: the robot
    catches up while it still moves. It stops SLOW_AHEAD_STOPS_SHORT_M before the route's
    end (see there: it used to walk to the end and park on the fault's approach); a route
    too short to leave MIN_TRAVEL_M of walking is redrawn."""
    fraction = float(rng.uniform(0.15, 0.35))
    start = route.point(fraction, float(rng.uniform(-0.1, 0.1)))
    drift = _side(rng) * float(rng.uniform(5.0, 15.0))
    direction = _rotate(route.along, drift)
    travel = (1.0 - fraction) * route.length - SLOW_AHEAD_STOPS_SHORT_M
    return start, direction, travel, {"along_fraction": round(fraction, 3), "drift_deg": round(drift, 1)}


def _side(rng) -> float:
    return 1.0 if rng.random() < 0.5 else -1.0


def _side_name(side: float) -> str:
    return "left" if side > 0 else "right"


def _rotate(v: Point, degrees: float) -> Point:
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return v[0] * c - v[1] * s, v[0] * s + v[1] * c


def _wrap_deg(angle: float) -> float:
    return (angle + 180.0) % 360.0 - 180.0
