"""Run a scenario: perceive → decide → move, until the robot stops, collides or runs out of time.

Run end (checked after every step, in this order):

* ``collision``: the footprint touches (clearance ≤ 0) an equipment wall or an obstacle,
  at a sample or, for an obstacle, between two (scenarios/contact.py); ``contact`` in
  metrics.json says which, when, and how fast the robot was going;
* ``arrived``: the robot has been stopped (speed below ``sim.end.stopped_speed_mps``) for
  ``sim.end.stopped_for_s`` and its front centre is within ``sim.end.arrive_radius_m``
  of the fault;
* ``stalled``: stopped as long, farther from the fault, *with no moving obstacle in its
  way* (the robot gave up);
* ``timeout``: ``sim.time_limit_s`` reached while the robot was still moving (or had not
  yet been stopped long enough to be called anything else);
* ``waiting``: ``sim.time_limit_s`` reached while the robot stood still for a moving
  obstacle that was still in its way.

A moving obstacle is *in the way* of a stopped robot while the rest of its path (from
where it is now to where it stops) passes within ``sim.end.waiting_clearance_m`` of the
robot's footprint. While that holds the robot is waiting, not stalled: the stall clock
starts again when the last such obstacle has gone, and the run goes on.

``arrived`` is the paper's criterion (within 30 cm, no contact). ``clean_success`` (and
``success``, the same value) is stricter: arrived *and* the footprint kept at least
``CLEAN_CLEARANCE_M`` (5 cm) from the equipment and from every obstacle over the whole
run.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from fuzzyspec.errors import Location, SpecError
from fuzzyspec.output_files import OutputFolder, csv_text, write_text

from . import geometry, sensing
from .contact import between_samples, fastest_leg_mps
from .controller import AVOID_DYNAMIC, AVOID_STATIC, Decision, HierarchicalController
from .geometry import Rectangle
from .hierarchy import Hierarchy
from .prepare import controller_for
from .provenance import provenance
from .robot import Robot, step_plan
from .world import CLEAN_CLEARANCE_M, World

ProgressCallback = Callable[[float, float], None]  # (simulated time, time limit), seconds


@dataclass
class Sample:
    """One row of trajectory.csv: the state at t and the command decided at t."""

    t: float
    x: float
    y: float
    heading: float
    speed: float
    steering: float
    acceleration_cmd: float
    steering_cmd: float
    yaw_rate: float
    decision: Decision


@dataclass
class RunResult:
    world: World
    outcome: str
    samples: list[Sample]
    obstacle_paths: dict[str, list[tuple[float, float]]]
    min_obstacle_clearance: dict[str, float]
    min_equipment_clearance: float
    final_fault_distance: float
    duration: float
    steps: int
    mode_switches: int
    robot: Robot  # at the end of the run
    contact: "Contact | None" = None
    time_waiting: float = 0.0                   # s stopped with a moving obstacle in the way
    in_the_way_at_end: tuple[str, ...] = ()     # obstacles in the way of the stopped robot at the end
    metrics: dict = field(default_factory=dict)
    hierarchy: Hierarchy | None = None  # the controller's rule files (provenance)

    def modes(self) -> list[str]:
        """The mode of every step (a lockstep result has them without building its samples)."""
        return [x.decision.mode for x in self.samples]


class Simulation:
    def __init__(self, world: World, hierarchy: Hierarchy | None = None):
        self.world = world
        self.hierarchy = hierarchy or controller_for(world)
        for system in self.hierarchy.systems.values():
            system.reset()  # a compiled hierarchy is shared between runs: no held output carries over
        check_protection_margin(world, self.hierarchy)
        self.controller = HierarchicalController(self.hierarchy)
        if world.spec is not None and world.spec.controller.kind == "mpc":
            from .mpc import MPCController  # scipy: only when asked for

            self.controller = MPCController.for_simulation(self)
        elif world.spec is not None and world.spec.controller.kind == "c":
            self.controller = c_controller_for(world, self.hierarchy)
        self.robot = Robot.at_centre(world.profile, *world.start)
        self.rng = np.random.default_rng(world.seed)
        self.t = 0.0

    def perceive(self) -> sensing.Perception:
        w, r = self.world, self.robot
        body = r.footprint()
        centre = (body.cx, body.cy)
        raw = sensing.sound_intensities(centre, body.heading, w.fault, w.fault_strength,
                                        noise_rel=w.microphone_noise_rel, rng=self.rng)
        return sensing.Perception(
            t=self.t,
            centre=centre,
            footprint=(body.length, body.width),
            heading=body.heading,
            speed=r.state.speed,
            velocity=r.velocity(),
            intensities=sensing.normalised(raw),
            equipment=sensing.nearest_equipment(centre, body.heading, w.equipment, w.protection_margin),
            obstacles=tuple(sensing.observe_obstacle(o, self.t, body) for o in w.obstacles),
        )

    def clearances(self) -> tuple[float, dict[str, float]]:
        body = self.robot.footprint()
        equipment = sensing.equipment_clearance(body, self.world.equipment)
        obstacles = {}
        for o in self.world.obstacles:
            ox, oy = o.position(self.t)
            obstacles[o.name] = sensing.geometry.rectangle_circle_clearance(body, ox, oy, o.radius)
        return equipment, obstacles

    def fault_distance(self) -> float:
        fx, fy = self.robot.front_centre()
        return sensing.geometry.norm(fx - self.world.fault[0], fy - self.world.fault[1])


def c_controller_for(world: World, hierarchy: Hierarchy):
    """The generated C controller; without a C compiler, one located line saying so."""
    from fuzzyspec.codegen.compiler import NoCompiler
    from fuzzyspec.source import read_document

    from .c_controller import CController

    try:
        return CController(hierarchy, precision=world.spec.controller.precision)  # type: ignore[union-attr]
    except NoCompiler as exc:
        try:
            where = read_document(world.source).location(("controller", "kind"))
        except SpecError:
            where = Location(world.source)
        raise SpecError.at(where, f"controller kind 'c' needs a C compiler: {exc}") from None


def check_protection_margin(world: World, hierarchy: Hierarchy) -> None:
    """The world's protection boundary must be the one the rule files were designed for.

    ``d_boundary`` is measured to the world's boundary; the hierarchy states the margin
    its breakpoints assume. Two different numbers would be a silent mismatch.
    """
    ours, theirs = world.protection_margin, hierarchy.spec.equipment.protection_margin_m
    if abs(ours - theirs) > 1e-9:
        raise SpecError.at(Location(world.source), f"world.protection_margin_m is {ours:g} m but the controller "
                           f"{hierarchy.source} is designed for equipment.protection_margin_m {theirs:g} m")


def run(world: World, *, hierarchy: Hierarchy | None = None, progress: ProgressCallback | None = None) -> RunResult:
    """Simulate ``world`` to its end; nothing is written (see :func:`write_outputs`)."""
    sim = Simulation(world, hierarchy)
    samples: list[Sample] = []
    paths = {o.name: [o.position(0.0)] for o in world.obstacles}
    min_equipment, min_obstacles = sim.clearances()
    previous = dict(min_obstacles)
    speeds = {o.name: fastest_leg_mps(o) for o in world.obstacles}
    substep_times = step_plan(world.profile, world.step, sim.robot.max_substep_s).times[::2]
    watch = EndWatch(world)
    contact: Contact | None = None
    steps = 0
    n_steps = int(round(world.time_limit / world.step))
    for steps in range(1, n_steps + 1):
        command, decision = sim.controller.decide(sim.perceive())
        s = sim.robot.state
        limited = sim.robot.limit(command)
        samples.append(Sample(sim.t, *sim.robot.centre(), s.heading, s.speed, s.steering,
                              limited.acceleration, limited.steering,
                              s.speed * math.tan(s.steering) / world.profile.wheelbase_m, decision))
        sim.robot.step(command, world.step)
        t0, sim.t = sim.t, steps * world.step
        for o in world.obstacles:
            paths[o.name].append(o.position(sim.t))
        equipment, sampled = sim.clearances()
        # a fast obstacle may touch the footprint between two samples (scenarios/contact.py)
        obstacles = between_samples(world, sim.robot, s, t0, previous, sampled, speeds, substep_times)
        previous = sampled
        min_equipment = min(min_equipment, equipment)
        for name, gap in obstacles.items():
            min_obstacles[name] = min(min_obstacles[name], gap)
        if progress is not None:
            progress(sim.t, world.time_limit)
        contact = contact_of(sim, equipment, obstacles)
        if contact is not None or watch.update(sim) is not None:
            break
    outcome = "collision" if contact is not None else watch.outcome or watch.at_time_limit()
    modes = [x.decision.mode for x in samples]
    result = RunResult(
        world=world,
        outcome=outcome,
        samples=samples,
        obstacle_paths=paths,
        min_obstacle_clearance=min_obstacles,
        min_equipment_clearance=min_equipment,
        final_fault_distance=sim.fault_distance(),
        duration=sim.t,
        steps=steps,
        mode_switches=sum(1 for a, b in zip(modes, modes[1:]) if a != b),
        robot=sim.robot,
        contact=contact,
        time_waiting=watch.time_waiting,
        in_the_way_at_end=watch.in_the_way,
        hierarchy=sim.hierarchy,
    )
    result.metrics = metrics_of(result)
    return result


@dataclass(frozen=True)
class Contact:
    """What the footprint touched first, when, and who was moving."""

    t: float
    equipment: tuple[str, ...]     # equipment walls touched
    obstacles: tuple[str, ...]     # obstacles touched
    robot_speed: float             # m/s
    obstacle_speeds: dict[str, float]


def contact_of(sim: Simulation, equipment_gap: float, obstacle_gaps: dict[str, float]) -> Contact | None:
    """The contact this step, or None when the footprint is clear of everything."""
    hit = tuple(name for name, gap in obstacle_gaps.items() if gap <= 0.0)
    if equipment_gap > 0.0 and not hit:
        return None
    body = sim.robot.footprint()
    walls = tuple(w.name for w in sim.world.equipment
                  if equipment_gap <= 0.0 and geometry.rectangle_segment_clearance(body, w.a, w.b) <= 0.0)
    moving = {o.name: math.hypot(*o.velocity(sim.t)) for o in sim.world.obstacles if o.name in hit}
    return Contact(sim.t, walls, hit, sim.robot.state.speed, moving)


def obstacles_in_the_way(world: World, t: float, body: Rectangle) -> tuple[str, ...]:
    """Moving obstacles whose path from now to where they stop passes within
    ``world.end.waiting_clearance`` of the footprint ``body`` (of a stopped robot)."""
    names = []
    for o in world.obstacles:
        vx, vy = o.velocity(t)
        if vx == 0.0 and vy == 0.0:
            continue
        ahead = [o.position(t)] + [p for ti, p in zip(o.motion.times, o.motion.points) if ti > t]
        gap = min(geometry.rectangle_segment_clearance(body, a, b) for a, b in zip(ahead, ahead[1:]))
        if gap - o.radius < world.end.waiting_clearance:
            names.append(o.name)
    return tuple(names)


class EndWatch:
    """The stop clocks: when a stopped robot has arrived, stalled, or is waiting.

    ``stopped_since`` runs whenever the robot stands still (arrival needs that long a
    stop near the fault); ``idle_since`` runs only while nothing is in its way (a stall
    needs that long a stop with no moving obstacle about to pass).
    """

    def __init__(self, world: World):
        self.world = world
        self.stopped_since: float | None = None
        self.idle_since: float | None = None
        self.in_the_way: tuple[str, ...] = ()
        self.time_waiting = 0.0
        self.outcome: str | None = None

    def update(self, sim: Simulation) -> str | None:
        """Advance by one step; the outcome if the run ends now, else None."""
        end, t = self.world.end, sim.t
        if sim.robot.state.speed >= end.stopped_speed:
            self.stopped_since = self.idle_since = None
            self.in_the_way = ()
            return None
        self.stopped_since = t if self.stopped_since is None else self.stopped_since
        self.in_the_way = obstacles_in_the_way(self.world, t, sim.robot.footprint())
        if self.in_the_way:
            self.idle_since = None
            self.time_waiting += self.world.step
        else:
            self.idle_since = t if self.idle_since is None else self.idle_since
        long_enough = end.stopped_for - 1e-9
        if t - self.stopped_since >= long_enough and sim.fault_distance() <= end.arrive_radius:
            self.outcome = "arrived"
        elif self.idle_since is not None and t - self.idle_since >= long_enough:
            self.outcome = "stalled"
        return self.outcome

    def at_time_limit(self) -> str:
        return "waiting" if self.in_the_way else "timeout"


def metrics_of(r: RunResult) -> dict:
    modes = r.modes()
    time_in = {m: round(modes.count(m) * r.world.step, 6) for m in sorted(set(modes))}
    cx, cy = r.robot.centre()
    clean = clean_success(r)
    return {
        "scenario": r.world.name,
        "outcome": r.outcome,
        "arrived": r.outcome == "arrived",
        "clean_success": clean,
        "success": clean,  # the same as clean_success (before issue 10 it meant outcome == "arrived")
        "final_fault_distance_m": r.final_fault_distance,
        "min_equipment_clearance_m": r.min_equipment_clearance,
        "min_obstacle_clearance_m": {
            "overall": min(r.min_obstacle_clearance.values()) if r.min_obstacle_clearance else None,
            "per_obstacle": dict(r.min_obstacle_clearance),
        },
        "equipment_contact": bool(r.contact and r.contact.equipment),
        "obstacle_contact": bool(r.contact and r.contact.obstacles),
        "contact": None if r.contact is None else {
            "t_s": r.contact.t, "equipment": list(r.contact.equipment), "obstacles": list(r.contact.obstacles),
            "robot_speed_mps": r.contact.robot_speed, "obstacle_speed_mps": dict(r.contact.obstacle_speeds)},
        "time_waiting_s": round(r.time_waiting, 6),
        "in_the_way_at_end": list(r.in_the_way_at_end),
        "duration_s": r.duration,
        "steps": r.steps,
        "mode_switches": r.mode_switches,
        "time_in_mode_s": time_in,
        # The fuzzy controller's avoidance modes only: an MPC run logs every step as "mpc".
        "avoidance_triggered": any(m in (AVOID_STATIC, AVOID_DYNAMIC) for m in modes),
        "final_pose": {"x": cx, "y": cy, "heading_deg": math.degrees(r.robot.state.heading),
                       "speed_mps": r.robot.state.speed},
        "reference": r.world.reference,
        "provenance": provenance(r.world, r.hierarchy),
    }


def clean_success(r: RunResult) -> bool:
    """Arrived, and the footprint kept CLEAN_CLEARANCE_M from everything all the way."""
    gaps = [r.min_equipment_clearance, *r.min_obstacle_clearance.values()]
    return r.outcome == "arrived" and min(gaps) >= CLEAN_CLEARANCE_M


TRAJECTORY_COLUMNS = (
    "t_s", "x_m", "y_m", "heading_deg", "v_mps", "steering_deg", "a_cmd_mps2", "steering_cmd_deg",
    "yaw_rate_degps", "mode", "priority_obstacle", "necessity", "theta_fault_deg", "d_boundary_m",
)


def trajectory_csv(result: RunResult) -> str:
    """trajectory.csv: one row per step."""
    names = [o.name for o in result.world.obstacles]
    return csv_text([list(TRAJECTORY_COLUMNS) + [f"urgency_{n}" for n in names]] + [_trajectory_row(s, names)
                                                                                     for s in result.samples])


def _trajectory_row(s: Sample, names: list[str]) -> list[str]:
    d = s.decision
    urgencies = d.urgencies
    return [
        f"{s.t:.4f}", f"{s.x:.5f}", f"{s.y:.5f}", f"{math.degrees(s.heading):.3f}", f"{s.speed:.5f}",
        f"{math.degrees(s.steering):.3f}", f"{s.acceleration_cmd:.5f}", f"{math.degrees(s.steering_cmd):.3f}",
        f"{math.degrees(s.yaw_rate):.3f}", d.mode, d.priority or "", f"{d.necessity:.4f}",
        f"{d.theta_fault:.3f}", f"{d.d_boundary:.4f}",
    ] + [f"{urgencies[n]:.4f}" for n in names]


def write_trajectory(result: RunResult, path: Path, *, force: bool = False) -> Path:
    return write_text(path, trajectory_csv(result), force=force)


def output_names(*, gif: bool = False) -> list[str]:
    """The files :func:`write_outputs` writes into a run's folder."""
    from .plots import PANELS  # matplotlib only when outputs are written

    return ["metrics.json", "trajectory.csv", *(f"{name}.png" for name in PANELS), "summary.png"] + \
        (["run.gif"] if gif else [])


def output_folder(out: str | Path | OutputFolder, *, force: bool = False) -> OutputFolder:
    return out if isinstance(out, OutputFolder) else OutputFolder(Path(out), force=force)


def write_outputs(result: RunResult, out: str | Path | OutputFolder, *, gif: bool = False,
                  force: bool = False) -> dict[str, Path]:
    """metrics.json, trajectory.csv, the PNG panels and optionally an animation, under the
    output-file rule (fuzzyspec/output_files.py): every name is checked before the first is written."""
    from . import plots  # matplotlib only when outputs are written

    folder = output_folder(out, force=force)
    folder.check(output_names(gif=gif))
    files = {"metrics": folder.write_text("metrics.json", json.dumps(result.metrics, indent=2) + "\n"),
             "trajectory": folder.write_text("trajectory.csv", trajectory_csv(result))}
    files.update(plots.write_panels(result, folder))
    if gif:
        files["animation"] = plots.write_animation(result, folder, "run.gif")
    return files


def run_scenario(world: World, out: str | Path | OutputFolder, *, progress: ProgressCallback | None = None,
                 gif: bool = False, hierarchy: Hierarchy | None = None, force: bool = False) -> RunResult:
    """Run and write everything into ``out``: what the CLI's ``simulate`` command needs.
    The outputs are checked before the run, so that a refusal costs no simulation."""
    folder = output_folder(out, force=force)
    folder.check(output_names(gif=gif))
    result = run(world, hierarchy=hierarchy, progress=progress)
    write_outputs(result, folder, gif=gif)
    return result
