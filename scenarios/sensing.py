"""What the robot senses: the fault's sound per microphone, the nearest equipment, obstacles.

The paper assumes "the sound intensity of the fault source is available" and gives no
sound field; this one is a modelling choice (GAP in TABLES.md), kept simple and stated:

* The fault is a point source of power ``strength``; intensity falls with the inverse
  square of the distance (free field), with distances below ``NEAR_FIELD_M`` held at
  it so that the field stays finite at the source.
* 16 microphones sit on a ring of radius ``ARRAY_RADIUS_M`` around the footprint
  centre, facing outwards every 22.5° in the contract's order F, SL, ..., SR (F = 0°,
  angles counter-clockwise = left). Each has a cardioid gain ``(1 + cos α) / 2``, α the
  angle between its axis and the direction to the source, so the microphone facing
  the source hears most and the one facing away hears nothing.
* Optional multiplicative Gaussian noise (relative standard deviation from the world
  file), drawn from the scenario's seeded generator, clipped at zero.

Distances to obstacles are given both centre-to-centre and as the clearance between
the robot's footprint and the obstacle's circle; the controller's hierarchy file
chooses which one is ``d_obs``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import geometry
from .geometry import Rectangle
from .world import Obstacle, Wall

MICROPHONES: tuple[str, ...] = (
    "F", "SL", "ML", "BL", "L", "BBL", "BML", "BSL", "B", "BSR", "BMR", "BBR", "R", "BR", "MR", "SR",
)
MICROPHONE_SPACING_RAD = math.radians(22.5)
ARRAY_RADIUS_M = 0.09  # just inside the 190 mm wide body
NEAR_FIELD_M = 0.05


def microphone_axis(index: int) -> float:
    """Axis of microphone ``index`` in the robot frame (rad, 0 = ahead, + = left)."""
    return index * MICROPHONE_SPACING_RAD


def cardioid_gain(off_axis_rad: float) -> float:
    return 0.5 * (1.0 + math.cos(off_axis_rad))


def off_axis_cosine(dx: float, dy: float, distance: float, axis_cos: float, axis_sin: float) -> float:
    """cos of the angle between a microphone's axis and the direction (dx, dy) to the
    source, as a dot product (no atan2, so numpy gives the same bits); a source at the
    microphone itself counts as on its axis."""
    return (dx * axis_cos + dy * axis_sin) / distance if distance > 0.0 else 1.0


def sound_intensities(
    centre: tuple[float, float],
    heading: float,
    source: tuple[float, float],
    strength: float,
    *,
    noise_rel: float = 0.0,
    rng: np.random.Generator | None = None,
) -> dict[str, float]:
    """Raw intensity S_j at each microphone (world units of power per m²)."""
    values = {}
    for j, label in enumerate(MICROPHONES):
        axis = heading + microphone_axis(j)
        c, s = math.cos(axis), math.sin(axis)
        mx = centre[0] + ARRAY_RADIUS_M * c
        my = centre[1] + ARRAY_RADIUS_M * s
        dx, dy = source[0] - mx, source[1] - my
        d = geometry.norm(dx, dy)
        r = max(d, NEAR_FIELD_M)
        values[label] = strength / (r * r) * (0.5 * (1.0 + off_axis_cosine(dx, dy, d, c, s)))
    if noise_rel > 0.0:
        if rng is None:
            raise ValueError("microphone noise needs the scenario's random generator")
        for label in values:
            values[label] = max(0.0, values[label] * (1.0 + noise_rel * rng.standard_normal()))
    return values


def normalised(intensities: dict[str, float]) -> dict[str, float]:
    """I_j = S_j / S_max (paper Sec. 3.2)."""
    peak = max(intensities.values())
    if peak <= 0.0:
        raise ValueError("no microphone hears the fault")
    return {label: s / peak for label, s in intensities.items()}


@dataclass(frozen=True)
class WallView:
    """One equipment wall as the robot sees it: distance and bearing of its nearest point."""

    wall: str
    distance: float              # centre of mass to the wall's nearest point
    bearing: float               # rad, robot frame


@dataclass(frozen=True)
class EquipmentView:
    """Nearest equipment: distances from the centre of mass, bearing in the robot frame.

    ``walls`` lists every equipment wall (nearest first), so that the controller can tell
    a corner from a single wall (scenarios/preprocessing.py, equipment_bearing_deg).
    """

    wall: str
    distance: float              # centre of mass to the equipment surface
    boundary_distance: float     # to the protection boundary (0 inside it)
    bearing: float               # rad, robot frame, toward the nearest equipment point
    walls: tuple[WallView, ...] = ()


def nearest_equipment(
    centre: tuple[float, float], heading: float, equipment: tuple[Wall, ...], margin: float
) -> EquipmentView:
    views = []
    for wall in equipment:
        px, py = geometry.closest_point_on_segment(*centre, wall.a, wall.b)
        d = geometry.norm(px - centre[0], py - centre[1])
        views.append(WallView(wall.name, d, _wrap_pi(geometry.atan2(py - centre[1], px - centre[0]) - heading)))
    views.sort(key=lambda v: v.distance)
    nearest = views[0]
    return EquipmentView(nearest.wall, nearest.distance, max(0.0, nearest.distance - margin), nearest.bearing,
                         tuple(views))


def equipment_clearance(body: Rectangle, equipment: tuple[Wall, ...]) -> float:
    """Smallest gap between the footprint and any equipment wall."""
    return min(geometry.rectangle_segment_clearance(body, w.a, w.b) for w in equipment)


@dataclass(frozen=True)
class ObstacleView:
    name: str
    radius: float
    position: tuple[float, float]          # world
    velocity: tuple[float, float]          # world, m/s
    centre_distance: float                 # robot centre of mass to obstacle centre
    clearance: float                       # footprint to obstacle surface
    bearing: float                         # rad, robot frame

    @property
    def speed(self) -> float:
        return geometry.norm(*self.velocity)


def observe_obstacle(obstacle: Obstacle, t: float, body: Rectangle) -> ObstacleView:
    x, y = obstacle.position(t)
    centre = (body.cx, body.cy)
    return ObstacleView(
        name=obstacle.name,
        radius=obstacle.radius,
        position=(x, y),
        velocity=obstacle.velocity(t),
        centre_distance=geometry.norm(x - centre[0], y - centre[1]),
        clearance=geometry.rectangle_circle_clearance(body, x, y, obstacle.radius),
        bearing=_wrap_pi(geometry.atan2(y - centre[1], x - centre[0]) - body.heading),
    )


@dataclass(frozen=True)
class Perception:
    """Everything the controller may use at one instant."""

    t: float
    centre: tuple[float, float]          # own footprint centre (centre of mass), world
    footprint: tuple[float, float]       # own length and width (m), centred on ``centre``
    heading: float                       # own heading, world (rad) — for velocity directions
    speed: float
    velocity: tuple[float, float]        # own velocity, world
    intensities: dict[str, float]        # normalised I_j
    equipment: EquipmentView
    obstacles: tuple[ObstacleView, ...]


def _wrap_pi(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


# -- the same senses for many robots at once (the lockstep runner) --------------------------
# Operation for operation the functions above (tests/test_model_arrays.py: same bits).
MICROPHONE_AXES = np.array([microphone_axis(j) for j in range(len(MICROPHONES))])


def sound_intensities_arrays(cx: np.ndarray, cy: np.ndarray, heading: np.ndarray, fx: np.ndarray, fy: np.ndarray,
                             strength: np.ndarray, noise_rel: np.ndarray | None = None,
                             normals: np.ndarray | None = None) -> np.ndarray:
    """:func:`sound_intensities` for N robots: (N, 16), microphones in contract order.

    ``normals`` (N, 16) are the standard normal draws of each robot's own generator
    for this step (rows without noise are left untouched)."""
    axis = heading[:, None] + MICROPHONE_AXES
    c, s = np.cos(axis), np.sin(axis)
    dx = fx[:, None] - (cx[:, None] + ARRAY_RADIUS_M * c)
    dy = fy[:, None] - (cy[:, None] + ARRAY_RADIUS_M * s)
    d = np.sqrt(dx * dx + dy * dy)
    r = np.maximum(d, NEAR_FIELD_M)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_off = np.where(d > 0.0, (dx * c + dy * s) / d, 1.0)
    values = strength[:, None] / (r * r) * (0.5 * (1.0 + cos_off))
    if noise_rel is not None and normals is not None:
        noisy = noise_rel > 0.0
        if noisy.any():
            values[noisy] = np.maximum(0.0, values[noisy] * (1.0 + noise_rel[noisy, None] * normals[noisy]))
    return values


def normalised_arrays(intensities: np.ndarray) -> np.ndarray:
    """:func:`normalised` row by row; ValueError if a robot hears nothing."""
    peak = intensities.max(axis=1)
    if not (peak > 0.0).all():
        raise ValueError("no microphone hears the fault")
    return intensities / peak[:, None]


def equipment_walls_arrays(cx: np.ndarray, cy: np.ndarray, heading: np.ndarray, ax: np.ndarray, ay: np.ndarray,
                           bx: np.ndarray, by: np.ndarray, present: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The :class:`WallView` of every equipment wall for N robots against (N, W) walls
    (``present`` marks the real ones): distance (+inf for padding) and bearing, each
    (N, W), in each world's equipment order (not sorted)."""
    px, py = geometry.closest_point_on_segment_arrays(cx[:, None], cy[:, None], ax, ay, bx, by)
    dx, dy = px - cx[:, None], py - cy[:, None]
    distance = np.where(present, np.sqrt(dx * dx + dy * dy), np.inf)
    bearing = (np.arctan2(dy, dx) - heading[:, None] + np.pi) % (2.0 * np.pi) - np.pi
    return distance, bearing


def nearest_equipment_arrays(cx: np.ndarray, cy: np.ndarray, heading: np.ndarray, ax: np.ndarray, ay: np.ndarray,
                             bx: np.ndarray, by: np.ndarray, present: np.ndarray, margin: np.ndarray
                             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`nearest_equipment` for N robots against (N, W) walls (``present`` marks the
    real ones, in each world's equipment order): distance, boundary distance, bearing
    and the index of the nearest wall (the first of equals, as the loop keeps it)."""
    d, bearings = equipment_walls_arrays(cx, cy, heading, ax, ay, bx, by, present)
    nearest = np.argmin(d, axis=1)
    rows = np.arange(len(cx))
    distance = d[rows, nearest]
    return distance, np.maximum(0.0, distance - margin), bearings[rows, nearest], nearest


def equipment_clearance_arrays(body: geometry.Rectangles, ax, ay, bx, by, present: np.ndarray) -> np.ndarray:
    """:func:`equipment_clearance` for N footprints: the smallest gap to the real walls."""
    gaps = geometry.rectangle_segment_clearance_arrays(body, ax, ay, bx, by)
    return np.where(present, gaps, np.inf).min(axis=1)


def observe_obstacles_arrays(body: geometry.Rectangles, heading: np.ndarray, ox: np.ndarray, oy: np.ndarray,
                             radius: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`observe_obstacle` for (N, M) obstacles: centre distance, footprint
    clearance and bearing (robot frame), each (N, M)."""
    dx, dy = ox - body.cx[:, None], oy - body.cy[:, None]
    centre_distance = np.sqrt(dx * dx + dy * dy)
    clearance = geometry.point_rectangle_distance_arrays(ox, oy, body.expand()) - radius
    bearing = (np.arctan2(dy, dx) - heading[:, None] + np.pi) % (2.0 * np.pi) - np.pi
    return centre_distance, clearance, bearing
