"""The world file: schema, validation with file:line errors, and the simulated cell.

A world file names one scenario: the cell and which of its walls are equipment, the
fault on the equipment, the robot and where it starts, the obstacles and how they
move, the controller hierarchy and the simulation settings. Distances are metres,
times seconds, speeds m/s; angles a person writes are degrees in ``*_deg`` fields and
are converted to radians here, once.

Coordinates: x to the right, y up, origin at the cell's bottom-left corner; a heading
of 90° faces up (+y). Walls are named ``left`` (x = 0), ``right`` (x = width),
``bottom`` (y = 0) and ``top`` (y = height). Walls that are not equipment are open
(the inspection route): they neither collide nor count for ``d_boundary``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from fuzzyspec.errors import Location, Problem, SpecError, did_you_mean
from fuzzyspec.source import Document, parse_document, read_document
from fuzzyspec.validation import validate

from fuzzyspec import builtins

from . import geometry
from .hierarchy import RuleFileChoice, sha256_of
from .overrides import OverriddenDocument, apply_overrides
from .robot import PROFILES, Robot, RobotProfile, footprint_of

WallName = Literal["left", "right", "bottom", "top"]
BUILTIN_PREFIX = builtins.PREFIX
# A fault point must lie on an equipment surface; 1 mm absorbs decimal round-off.
ON_WALL_TOLERANCE_M = 1e-3
# A clean success keeps the footprint this far from the equipment and every obstacle all
# the way (issue 5's goal, footprint to surface); the runner and the generator share it.
CLEAN_CLEARANCE_M = 0.05
# The limits of one run, part of the world file's language (docs/workflow.md). Memory
# grows with the steps (~1.6 KB of samples each) and time with the sub-steps, so a file
# (or a --set) cannot ask for a run that never ends or fills the machine:
MAX_TIME_LIMIT_S = 3600.0   # one simulated hour; the shipped worlds need 120-150 s
MAX_STEP_S = 1.0            # a control step; ≤ 100 integration sub-steps of 10 ms each
MAX_STEPS = 100_000         # control steps per run, time_limit_s / step_s (~160 MB of samples)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)  # "0.5" is not a number


class PointSpec(_Strict):
    x: float = Field(allow_inf_nan=False)
    y: float = Field(allow_inf_nan=False)


class PoseSpec(PointSpec):
    heading_deg: float = Field(allow_inf_nan=False)


class CellSpec(_Strict):
    width_m: float = Field(gt=0, allow_inf_nan=False)
    height_m: float = Field(gt=0, allow_inf_nan=False)
    equipment_walls: list[WallName] = Field(min_length=1)
    protection_margin_m: float = Field(ge=0, allow_inf_nan=False)

    @model_validator(mode="after")
    def _walls_once(self) -> "CellSpec":
        repeated = sorted({w for w in self.equipment_walls if self.equipment_walls.count(w) > 1})
        if repeated:
            raise ValueError(f"equipment wall listed twice: {', '.join(repeated)}")
        return self


class FaultSpec(_Strict):
    position: PointSpec
    strength: float = Field(gt=0, allow_inf_nan=False, description="source power, arbitrary units")


class SensingSpec(_Strict):
    microphone_noise_rel: float = Field(ge=0, allow_inf_nan=False)


class RobotSpec(_Strict):
    profile: str
    start: PoseSpec


class WaypointSpec(_Strict):
    t_s: float = Field(ge=0, allow_inf_nan=False)
    x: float = Field(allow_inf_nan=False)
    y: float = Field(allow_inf_nan=False)


class MotionSpec(_Strict):
    """Either a constant velocity between start_s and stop_s, or timed way-points."""

    velocity_mps: PointSpec | None = None
    start_s: float | None = Field(default=None, ge=0, allow_inf_nan=False)
    stop_s: float | None = Field(default=None, gt=0, allow_inf_nan=False)
    waypoints: list[WaypointSpec] | None = Field(default=None, min_length=2)

    @model_validator(mode="after")
    def _one_kind(self) -> "MotionSpec":
        if (self.velocity_mps is None) == (self.waypoints is None):
            raise ValueError("give exactly one of 'velocity_mps' (with start_s, stop_s) or 'waypoints'")
        if self.velocity_mps is not None:
            if self.start_s is None or self.stop_s is None:
                raise ValueError("a velocity motion needs 'start_s' and 'stop_s' (when it starts and stops moving)")
            if self.stop_s <= self.start_s:
                raise ValueError(f"stop_s ({self.stop_s}) must be after start_s ({self.start_s})")
        else:
            if self.start_s is not None or self.stop_s is not None:
                raise ValueError("way-point motion takes its start and stop from the way-point times; remove start_s/stop_s")
            times = [w.t_s for w in self.waypoints]
            if any(b <= a for a, b in zip(times, times[1:])):
                raise ValueError(f"way-point times must increase strictly (got {times})")
        return self


class ObstacleSpec(_Strict):
    radius_m: float = Field(gt=0, allow_inf_nan=False)
    position: PointSpec | None = None
    motion: MotionSpec | None = None

    @model_validator(mode="after")
    def _has_position(self) -> "ObstacleSpec":
        by_waypoints = self.motion is not None and self.motion.waypoints is not None
        if by_waypoints and self.position is not None:
            raise ValueError("an obstacle moving along way-points starts at its first way-point; remove 'position'")
        if not by_waypoints and self.position is None:
            raise ValueError("missing required key 'position'")
        return self


class ControllerSpec(_Strict):
    hierarchy: str = Field(min_length=1)
    # Single rule files replacing the hierarchy's, by role (paths relative to this file,
    # or builtin:NAME): `rules: {navigation: my_navigation.yaml}`.
    rules: RuleFileChoice | None = None
    # `mpc`: the MPC baseline (scenarios/mpc.py; needs the mpc extra) drives the robot
    # instead; the hierarchy still sets the protection margin the world is checked against.
    # `c`: the same hierarchy as generated C (scenarios/c_controller.py), built with the
    # system's C compiler and called through ctypes; `precision` is its real type.
    kind: Literal["fuzzy", "mpc", "c"] = "fuzzy"
    precision: Literal["double", "float"] = "double"

    @model_validator(mode="after")
    def _precision_for_c(self) -> "ControllerSpec":
        if self.precision != "double" and self.kind != "c":
            raise ValueError(f"'precision' is a setting of controller kind 'c', not '{self.kind}'")
        return self


class EndSpec(_Strict):
    arrive_radius_m: float = Field(gt=0, allow_inf_nan=False)
    stopped_speed_mps: float = Field(gt=0, allow_inf_nan=False)
    stopped_for_s: float = Field(gt=0, allow_inf_nan=False)
    # A stopped robot is "waiting", not stalled, while a moving obstacle's remaining path
    # passes this close to its footprint (runner.py). 1.5 m is beyond the largest dynamic
    # safety radius the shipped controller keeps from a 0.2 m/s obstacle while stopped
    # (1.3 m, diagnostic_robot.yaml); a larger value only delays a "stalled" verdict.
    waiting_clearance_m: float = Field(default=1.5, gt=0, allow_inf_nan=False)


def _within_run_limit(name: str, value: float, limit: float, what: str) -> float:
    """``value`` if it is at most the documented ``limit`` of a run, else the refusal."""
    if value > limit:
        raise ValueError(f"{name} {value:g} s is beyond the limit of {limit:g} s {what} "
                         f"(docs/workflow.md, 'Limits of a run')")
    return value


class SimSpec(_Strict):
    step_s: float = Field(gt=0, allow_inf_nan=False, description=(
        f"control step, s: 0 < step_s ≤ {MAX_STEP_S:g} (integrated in sub-steps of at most 10 ms), and at most "
        f"{MAX_STEPS:,} steps per run (time_limit_s / step_s)"))
    time_limit_s: float = Field(gt=0, allow_inf_nan=False, description=(
        f"simulated time before the run ends as timeout or waiting, s: at most {MAX_TIME_LIMIT_S:g} "
        f"(and {MAX_STEPS:,} steps of step_s)"))
    end: EndSpec

    @field_validator("step_s")
    @classmethod
    def _step_within_limit(cls, value: float) -> float:
        return _within_run_limit("step_s", value, MAX_STEP_S, "per control step")

    @field_validator("time_limit_s")
    @classmethod
    def _time_within_limit(cls, value: float) -> float:
        return _within_run_limit("time_limit_s", value, MAX_TIME_LIMIT_S, "of simulated time")

    @model_validator(mode="after")
    def _limit_after_step(self) -> "SimSpec":
        if self.time_limit_s < self.step_s:
            raise ValueError(f"time_limit_s ({self.time_limit_s}) is shorter than one step ({self.step_s})")
        if round(self.time_limit_s / self.step_s) > MAX_STEPS:  # the runner's count of steps
            raise ValueError(f"time_limit_s / step_s = {self.time_limit_s / self.step_s:,.0f} steps is beyond the "
                             f"limit of {MAX_STEPS:,} steps per run (docs/workflow.md, 'Limits of a run')")
        return self


class ExpectSpec(_Strict):
    """Behaviour the paper describes, checked from the logged modes and priority (scenarios/reproduce.py)."""

    never_leaves_navigation: bool | None = None
    avoids_to: Literal["left", "right"] | None = None   # sign of the steering in the first avoidance
    returns_to_navigation: bool | None = None            # avoidance, then navigation to the end
    priority_sequence: list[str] | None = Field(default=None, min_length=1)  # avoided obstacles, in order


class ReferenceSpec(_Strict):
    """Figures the paper reports for this scenario (compared, never used to steer)."""

    source: str
    min_obstacle_clearance_m: float | dict[str, float] | None = None
    min_equipment_clearance_m: float | None = None
    final_fault_distance_m: float | None = None
    note: str | None = None
    expect: ExpectSpec | None = None


class GeneratedSpec(_Strict):
    """Where a generated world came from (scenarios/generate.py); not used to run it."""

    family: str
    kind: str                      # the moving obstacle's encounter (crossing, head-on, ...) or "none"
    seed: int
    index: int = Field(ge=0)
    generator: str                 # the generator's version, e.g. "fuzzy-diag worlds 1"


class WorldFile(_Strict):
    schema_version: Literal[1]
    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$")
    description: str
    seed: int
    world: CellSpec
    fault: FaultSpec
    sensing: SensingSpec
    robot: RobotSpec
    obstacles: dict[str, ObstacleSpec] = Field(default_factory=dict)
    controller: ControllerSpec
    sim: SimSpec
    reference: ReferenceSpec | None = None
    generated: GeneratedSpec | None = None

    @field_validator("name")
    @classmethod
    def _name_is_a_folder_name(cls, value: str) -> str:
        # simulate writes into runs/NAME by default: "." or ".." would put the files elsewhere
        if value in (".", ".."):
            raise ValueError(f"'{value}' cannot name a scenario (it is the name of a folder's own link)")
        return value


# ---------------------------------------------------------------------------------
# The runtime world (SI, radians)


@dataclass(frozen=True)
class Wall:
    name: str
    a: tuple[float, float]
    b: tuple[float, float]


@dataclass(frozen=True)
class Motion:
    """Piecewise-linear path: the obstacle is at ``points[i]`` at ``times[i]``.

    Before the first time it waits at the first point, after the last it stays at the
    last; in between it moves at constant speed along each leg.
    """

    times: tuple[float, ...]
    points: tuple[tuple[float, float], ...]

    def position(self, t: float) -> tuple[float, float]:
        i = self._leg(t)
        if i is None:
            return self.points[0] if t <= self.times[0] else self.points[-1]
        (t0, t1), (p0, p1) = self.times[i : i + 2], self.points[i : i + 2]
        f = (t - t0) / (t1 - t0)
        return p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1])

    def velocity(self, t: float) -> tuple[float, float]:
        i = self._leg(t)
        if i is None:
            return 0.0, 0.0
        (t0, t1), (p0, p1) = self.times[i : i + 2], self.points[i : i + 2]
        return (p1[0] - p0[0]) / (t1 - t0), (p1[1] - p0[1]) / (t1 - t0)

    def _leg(self, t: float) -> int | None:
        """The leg being travelled at t (half-open [t_i, t_i+1)), or None when still."""
        for i in range(len(self.times) - 1):
            if self.times[i] <= t < self.times[i + 1]:
                return i
        return None


@dataclass(frozen=True)
class Obstacle:
    name: str
    radius: float
    motion: Motion

    def position(self, t: float) -> tuple[float, float]:
        return self.motion.position(t)

    def velocity(self, t: float) -> tuple[float, float]:
        return self.motion.velocity(t)

    def path_times(self) -> tuple[float, ...]:
        return self.motion.times


@dataclass(frozen=True)
class EndCondition:
    arrive_radius: float
    stopped_speed: float
    stopped_for: float
    waiting_clearance: float = 1.5


@dataclass(frozen=True)
class World:
    name: str
    description: str
    source: str
    seed: int
    width: float
    height: float
    equipment: tuple[Wall, ...]
    protection_margin: float
    fault: tuple[float, float]
    fault_strength: float
    microphone_noise_rel: float
    profile: RobotProfile
    start: tuple[float, float, float]  # footprint centre x, y and heading (rad)
    obstacles: tuple[Obstacle, ...]
    hierarchy_path: Path
    step: float
    time_limit: float
    end: EndCondition
    reference: dict[str, Any] | None = None
    spec: WorldFile | None = field(default=None, repr=False, compare=False)
    # controller.rules: (role, file) replacing the hierarchy's rule file for that role
    rule_files: tuple[tuple[str, Path], ...] = ()
    # the --set items that changed this world (provenance; the paper's figures no longer apply)
    overrides: tuple[str, ...] = ()
    source_sha256: str = ""


def cell_walls(width: float, height: float) -> dict[str, Wall]:
    return {
        "left": Wall("left", (0.0, 0.0), (0.0, height)),
        "right": Wall("right", (width, 0.0), (width, height)),
        "bottom": Wall("bottom", (0.0, 0.0), (width, 0.0)),
        "top": Wall("top", (0.0, height), (width, height)),
    }


def motion_of(spec: ObstacleSpec) -> Motion:
    if spec.motion is None:
        p = (spec.position.x, spec.position.y)
        return Motion((0.0,), (p,))
    m = spec.motion
    if m.waypoints is not None:
        return Motion(tuple(w.t_s for w in m.waypoints), tuple((w.x, w.y) for w in m.waypoints))
    p0 = (spec.position.x, spec.position.y)
    moving = m.stop_s - m.start_s
    p1 = (p0[0] + m.velocity_mps.x * moving, p0[1] + m.velocity_mps.y * moving)
    return Motion((m.start_s, m.stop_s), (p0, p1))


# ---------------------------------------------------------------------------------
# Loading


def load_world(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> World:
    """Read, override (``path=value``), validate and check a world file."""
    return world_from_document(read_document(path), Path(path), sha256_of(Path(path)), overrides)


def world_from_text(text: str, path: str | Path) -> World:
    """The world a file at ``path`` holding ``text`` would load as (for files not yet written)."""
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()  # the file's, once written as UTF-8
    return world_from_document(parse_document(text, str(path)), Path(path), digest)


def world_from_document(doc: Document, path: Path, source_sha256: str,
                        overrides: list[str] | tuple[str, ...] = ()) -> World:
    """Override, validate and check a parsed world file; ``path`` locates relative hierarchy files."""
    if not isinstance(doc.data, dict):
        raise SpecError([doc.problem((), "a world file must be a mapping of keys (schema_version, name, world, ...)")])
    overridden = apply_overrides(doc.data, list(overrides))
    doc = OverriddenDocument(doc.file, doc.data, doc.value_positions, doc.key_positions, overridden=overridden)
    spec = validate(doc, WorldFile)
    world = build_world(spec, doc, path)
    return dataclasses.replace(world, overrides=tuple(overrides), source_sha256=source_sha256)


def build_world(spec: WorldFile, doc: Document, path: Path) -> World:
    """Check what the schema cannot (geometry, files) and build the runtime world."""
    problems: list[Problem] = []

    def problem(where: tuple, message: str, *, key: bool = False) -> None:
        problems.append(doc.problem(where, message, key=key))

    walls = cell_walls(spec.world.width_m, spec.world.height_m)
    equipment = tuple(walls[w] for w in spec.world.equipment_walls)

    profile = PROFILES.get(spec.robot.profile)
    if profile is None:
        problem(("robot", "profile"), f"unknown robot profile '{spec.robot.profile}'"
                f"{did_you_mean(spec.robot.profile, PROFILES)}; known: {', '.join(sorted(PROFILES))}")

    fault = (spec.fault.position.x, spec.fault.position.y)
    _check_fault_on_equipment(fault, equipment, walls, problem)

    obstacles = tuple(Obstacle(name, o.radius_m, motion_of(o)) for name, o in spec.obstacles.items())
    for obstacle in obstacles:
        _check_obstacle_clear_of_equipment(obstacle, equipment, spec.obstacles[obstacle.name], problem)

    start = (spec.robot.start.x, spec.robot.start.y, math.radians(spec.robot.start.heading_deg))
    _check_start_in_cell(start, spec.world.width_m, spec.world.height_m, problem)
    if profile is not None:
        _check_start(profile, start, obstacles, equipment, problem)

    _check_named_obstacles(spec, problem)

    def base_of(where: tuple) -> Path:
        """A file named in the world file is relative to it; one given by --set, to where the user typed it."""
        given_by_set = isinstance(doc, OverriddenDocument) and doc.overrides(where)
        return Path.cwd() if given_by_set else path.parent

    where = ("controller", "hierarchy")
    hierarchy = _existing_file(spec.controller.hierarchy, base_of(where), where, "hierarchy file", problem)
    rule_files = []
    for role, reference in (spec.controller.rules.chosen() if spec.controller.rules else {}).items():
        where = ("controller", "rules", role)
        rule_files.append((role, _existing_file(reference, base_of(where), where, f"rule file for '{role}'", problem)))

    if problems:
        raise SpecError(problems)
    return World(
        name=spec.name,
        description=spec.description,
        source=str(path),
        seed=spec.seed,
        width=spec.world.width_m,
        height=spec.world.height_m,
        equipment=equipment,
        protection_margin=spec.world.protection_margin_m,
        fault=fault,
        fault_strength=spec.fault.strength,
        microphone_noise_rel=spec.sensing.microphone_noise_rel,
        profile=profile,
        start=start,
        obstacles=obstacles,
        hierarchy_path=hierarchy,
        step=spec.sim.step_s,
        time_limit=spec.sim.time_limit_s,
        end=EndCondition(spec.sim.end.arrive_radius_m, spec.sim.end.stopped_speed_mps, spec.sim.end.stopped_for_s,
                         spec.sim.end.waiting_clearance_m),
        reference=spec.reference.model_dump(exclude_none=True) if spec.reference else None,
        spec=spec,
        rule_files=tuple(rule_files),
    )


def resolve_hierarchy(text: str, base: Path) -> Path:
    """``builtin:NAME`` → the shipped ``rulebases/NAME.yaml``; otherwise relative to ``base``."""
    return builtins.resolve_reference(text, base)


def _existing_file(reference: str, base: Path, where: tuple, what: str, problem) -> Path:
    """The file ``reference`` names (relative to ``base``, or builtin:); a problem at ``where`` if none."""
    try:
        target = builtins.resolve_reference(reference, base)
    except builtins.BuiltinNotFound as exc:
        problem(where, f"{what}: {exc.problems[0].message}")
        return Path(reference)
    if not target.is_file():
        problem(where, f"{what} not found: {target}")
    return target


def _check_fault_on_equipment(fault, equipment, walls, problem) -> None:
    gaps = {w.name: geometry.point_segment_distance(*fault, w.a, w.b) for w in equipment}
    nearest = min(gaps, key=gaps.get)
    if gaps[nearest] > ON_WALL_TOLERANCE_M:
        names = ", ".join(w.name for w in equipment)
        problem(("fault", "position"), f"the fault ({fault[0]:g}, {fault[1]:g}) is not on equipment: the nearest "
                f"equipment wall, '{nearest}', is {gaps[nearest]:.3f} m away (equipment walls: {names})")


def _check_named_obstacles(spec: WorldFile, problem) -> None:
    """Obstacle names in ``reference`` (per-obstacle clearances, priority_sequence) must exist."""
    if spec.reference is None:
        return
    known = list(spec.obstacles)
    clearances = spec.reference.min_obstacle_clearance_m
    named = [(("reference", "min_obstacle_clearance_m", n), n) for n in clearances] if isinstance(clearances, dict) else []
    expect = spec.reference.expect
    if expect is not None and expect.priority_sequence:
        named += [(("reference", "expect", "priority_sequence", i), n) for i, n in enumerate(expect.priority_sequence)]
    for where, name in named:
        if name not in known:
            problem(where, f"no obstacle named '{name}'{did_you_mean(name, known)}; obstacles: {', '.join(known) or 'none'}")


def _check_obstacle_clear_of_equipment(obstacle, equipment, spec: ObstacleSpec, problem) -> None:
    """In continuous time: each leg of the obstacle's path (a still obstacle: its point)
    against each equipment wall, as the distance between two segments."""
    where = ("obstacles", obstacle.name, "motion" if spec.motion is not None else "position")
    times, points = obstacle.motion.times, obstacle.motion.points
    legs = list(zip(zip(times, times[1:]), zip(points, points[1:]))) or [((times[0], times[0]), (points[0], points[0]))]
    for (t0, t1), (p0, p1) in legs:
        for wall in equipment:
            distance, f = geometry.segment_segment_distance(p0, p1, wall.a, wall.b)
            if distance >= obstacle.radius:
                continue
            depth = obstacle.radius - distance
            if spec.motion is None:
                problem(where, f"obstacle '{obstacle.name}' (r {obstacle.radius:g} m at ({p0[0]:g}, {p0[1]:g})) "
                        f"reaches into the '{wall.name}' equipment wall by {depth:.3f} m")
            else:
                t = _first_touch(p0, p1, wall, obstacle.radius, f)
                x, y = p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])
                problem(where, f"obstacle '{obstacle.name}' (r {obstacle.radius:g} m) reaches into the '{wall.name}' "
                        f"equipment wall by {depth:.3f} m (it first touches it at t = {t0 + t * (t1 - t0):g} s, at ({x:g}, {y:g}))")
            return


def _first_touch(p0, p1, wall, radius: float, deepest: float) -> float:
    """Where along the leg the circle first touches the wall: the distance to a segment
    is convex along a straight leg, so it falls through the radius once before ``deepest``."""
    def distance(f: float) -> float:
        return geometry.point_segment_distance(p0[0] + f * (p1[0] - p0[0]), p0[1] + f * (p1[1] - p0[1]), wall.a, wall.b)

    if distance(0.0) < radius:
        return 0.0
    lo, hi = 0.0, deepest
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if distance(mid) >= radius else (lo, mid)
    return hi


def _check_start_in_cell(start, width: float, height: float, problem) -> None:
    """The robot starts in the cell (its centre may sit on an edge: inspection points are
    on the open bottom edge); a start outside would never meet the equipment at all."""
    x, y, _ = start
    if not (0.0 <= x <= width and 0.0 <= y <= height):
        problem(("robot", "start"), f"the start ({x:g}, {y:g}) is outside the {width:g} × {height:g} m cell")


def _check_start(profile, start, obstacles, equipment, problem) -> None:
    robot = Robot.at_centre(profile, *start)
    body = footprint_of(profile, robot.state)
    for obstacle in obstacles:
        ox, oy = obstacle.position(0.0)
        gap = geometry.rectangle_circle_clearance(body, ox, oy, obstacle.radius)
        if gap <= 0:
            problem(("robot", "start"), f"the robot starts inside obstacle '{obstacle.name}' "
                    f"(its footprint overlaps the obstacle at t = 0 by {-gap:.3f} m)")
    for wall in equipment:
        if geometry.rectangle_segment_clearance(body, wall.a, wall.b) <= 0:
            problem(("robot", "start"), f"the robot's footprint at the start touches the '{wall.name}' equipment wall")
