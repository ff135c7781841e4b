"""Many worlds stepped together: the lockstep runner.

:func:`run_lockstep` runs N worlds with one hierarchy and one control step as numpy
arrays: sensing, the hierarchy's decisions (:class:`~.array_controller.ArrayController`,
each rule file once per step for all robots that need it), the robot's integration and
the run ends, exactly as :func:`~.runner.run` does them one world at a time, in the same
order and with the same arithmetic (:mod:`.robot`, :mod:`.geometry` and :mod:`.sensing`
hold each function in both forms). Worlds end independently; a world that has ended
leaves the arrays, so the rest run on dense arrays.

Each world's result is a :class:`~.runner.RunResult` with the one-robot runner's
metrics; with ``keep_samples`` its samples, decisions and obstacle paths too (so
``runner.write_outputs`` writes the same trajectory.csv and panels), built when first
read from compact per-world columns (picklable, cheap to send back from a worker).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from . import contact, geometry, sensing
from .array_controller import MODES, ArrayController, Decisions, Sensed
from .cell_arrays import MAX_SUBSTEP_S, CellArrays
from .hierarchy import Hierarchy
from .robot import Robot, RobotState, advance_arrays, limit_arrays, step_plan
from .runner import EndWatch, RunResult, Sample, check_protection_margin, contact_of, metrics_of
from .world import World

NOISE_BLOCK = 64  # steps of microphone noise drawn at once (the same stream as one by one)
SAMPLE_FIELDS = ("x", "y", "heading", "speed", "steering", "acceleration_cmd", "steering_cmd")
DECISION_FIELDS = ("theta_fault", "theta_boundary", "d_boundary", "delta_theta", "necessity", "steering_deg", "traction",
                   "mode_traction")


# -- what a run keeps ------------------------------------------------------------------------
class LazySamples(Sequence):
    """One world's samples, kept as columns and built into :class:`~.runner.Sample` objects
    on first use. ``modes`` is there without building anything."""

    def __init__(self, world: World, modes: list[str], columns: dict[str, np.ndarray] | None):
        self.world = world
        self.modes = modes
        self.columns = columns
        self._built: list[Sample] | None = None

    def __len__(self) -> int:
        return len(self.modes)

    def __getitem__(self, index):
        return self._samples()[index]

    def __iter__(self):
        return iter(self._samples())

    def __add__(self, other: list) -> list[Sample]:
        return self._samples() + list(other)

    def __eq__(self, other) -> bool:
        return list(self) == list(other) if isinstance(other, (list, LazySamples)) else NotImplemented

    def _samples(self) -> list[Sample]:
        if self._built is None:
            if self.columns is None:
                raise ValueError(f"{self.world.name}: run with keep_samples=True to keep the trajectory")
            self._built = self._build()
        return self._built

    def _build(self) -> list[Sample]:
        c = {k: v.tolist() for k, v in self.columns.items()}
        names = tuple(o.name for o in self.world.obstacles)
        wheelbase, step = self.world.profile.wheelbase_m, self.world.step
        decisions = Decisions(**{k: self.columns[k] for k in self.columns if k not in SAMPLE_FIELDS})
        samples = []
        for i in range(len(self.modes)):
            t = 0.0 if i == 0 else i * step
            speed, steering = c["speed"][i], c["steering"][i]
            samples.append(Sample(t, c["x"][i], c["y"][i], c["heading"][i], speed, steering, c["acceleration_cmd"][i],
                                  c["steering_cmd"][i], speed * math.tan(steering) / wheelbase, decisions.decision(i, names)))
        return samples

    def __reduce__(self):  # send the columns, not the objects built from them
        return (LazySamples, (self.world, self.modes, self.columns))


@dataclass
class LockstepResult(RunResult):
    def modes(self) -> list[str]:
        return self.samples.modes


class _Recorder:
    """Per-step records of the running worlds, (steps, worlds[, obstacles]) buffers."""

    def __init__(self, n_worlds: int, n_steps: int, n_obstacles: int, keep_samples: bool):
        self.mode = np.zeros((n_steps, n_worlds), dtype=np.int8)
        self.keep = keep_samples
        if keep_samples:
            self.floats = {k: np.zeros((n_steps, n_worlds)) for k in SAMPLE_FIELDS + DECISION_FIELDS}
            self.priority = np.full((n_steps, n_worlds), -1, dtype=np.intp)
            self.obstacles = {k: np.zeros((n_steps, n_worlds, n_obstacles), dtype=bool if k in ("moving", "give_way") else float)
                              for k in Decisions.OBSTACLE_FIELDS}

    def record(self, k: int, rows: np.ndarray, sample: dict[str, np.ndarray], d: Decisions) -> None:
        self.mode[k, rows] = d.mode
        if not self.keep:
            return
        for name, values in sample.items():
            self.floats[name][k, rows] = values
        for name in DECISION_FIELDS:
            self.floats[name][k, rows] = getattr(d, name)
        self.priority[k, rows] = d.priority
        for name in Decisions.OBSTACLE_FIELDS:
            self.obstacles[name][k, rows] = getattr(d, name)

    def samples(self, world: World, n: int, steps: int) -> LazySamples:
        modes = [MODES[m] for m in self.mode[:steps, n].tolist()]
        if not self.keep:
            return LazySamples(world, modes, None)
        columns = {k: v[:steps, n].copy() for k, v in self.floats.items()}
        columns["mode"] = self.mode[:steps, n].copy()
        columns["priority"] = self.priority[:steps, n].copy()
        columns.update({k: v[:steps, n].copy() for k, v in self.obstacles.items()})
        return LazySamples(world, modes, columns)


class _WorldView:
    """What the one-robot runner's end checks read of a simulation, for one lockstep world."""

    def __init__(self, world: World, t: float, robot: Robot):
        self.world, self.t, self.robot = world, t, robot

    def fault_distance(self) -> float:
        fx, fy = self.robot.front_centre()
        return geometry.norm(fx - self.world.fault[0], fy - self.world.fault[1])


# -- the loop --------------------------------------------------------------------------------
def run_lockstep(worlds: list[World], hierarchy: Hierarchy, *, keep_samples: bool = True) -> list[RunResult]:
    """Every world to its end, together; results in the order given (see module doc)."""
    for w in worlds:
        check_protection_margin(w, hierarchy)
    batch = _Batch(worlds, hierarchy, keep_samples)
    batch.run()
    return batch.results()


class _Batch:
    def __init__(self, worlds: list[World], hierarchy: Hierarchy, keep_samples: bool):
        self.worlds = worlds
        self.cells = CellArrays.of(worlds)
        n, m = self.cells.radius.shape
        self.controller = ArrayController(hierarchy, n, m)
        self.plan = step_plan(worlds[0].profile, self.cells.step, MAX_SUBSTEP_S)
        starts = [Robot.at_centre(w.profile, *w.start).state for w in worlds]
        self.state = tuple(np.array([getattr(s, f) for s in starts]) for f in ("x", "y", "heading", "speed", "steering"))
        self.rows = np.arange(n)                 # batch index of each running world
        self.recorder = _Recorder(n, int(self.cells.n_steps.max()), m, keep_samples)
        self.rngs = [np.random.default_rng(w.seed) for w in worlds]
        self.normals = np.zeros((n, NOISE_BLOCK, len(sensing.MICROPHONES)))
        # what each world ends with, by batch index
        self.outcome = ["timeout"] * n
        self.watches = [EndWatch(w) for w in worlds]
        self.dirty = np.zeros(n, dtype=bool)       # a watch whose clocks are not all reset
        self.contacts: list = [None] * n
        self.steps = np.zeros(n, dtype=np.intp)
        self.final = [None] * n
        self.min_equipment = np.zeros(n)
        self.min_obstacles = np.zeros((n, m))

    # -- one instant's geometry ----------------------------------------------------------
    def _body(self, cells: CellArrays) -> geometry.Rectangles:
        x, y, heading = self.state[:3]
        c, s = np.cos(heading), np.sin(heading)
        off = cells.profiles.centre_offset
        return geometry.Rectangles(x + off * c, y + off * s, c, s, cells.profiles.length / 2.0, cells.profiles.width / 2.0)

    def _around(self, cells: CellArrays, body: geometry.Rectangles, t: float):
        """Obstacles at time t seen from ``body`` (velocity, centre distance, clearance,
        bearing, position), and the footprint's clearances."""
        ox, oy, vx, vy = cells.motion.at(np.full(len(self.rows), t))
        centre_distance, clearance, bearing = sensing.observe_obstacles_arrays(body, self.state[2], ox, oy, cells.radius)
        equipment = sensing.equipment_clearance_arrays(body, cells.walls_ax, cells.walls_ay, cells.walls_bx,
                                                       cells.walls_by, cells.walls_present)
        return (vx, vy, centre_distance, clearance, bearing, ox, oy), equipment

    def _normals(self, cells: CellArrays, k: int) -> np.ndarray | None:
        noisy = cells.noise > 0.0
        if not noisy.any():
            return None
        block = k % NOISE_BLOCK
        if block == 0:
            for n in self.rows[noisy]:
                self.normals[n] = self.rngs[n].standard_normal((NOISE_BLOCK, len(sensing.MICROPHONES)))
        return self.normals[self.rows, block]

    def _sense(self, cells: CellArrays, body: geometry.Rectangles, seen, t: float, k: int) -> Sensed:
        heading, speed = self.state[2], self.state[3]
        raw = sensing.sound_intensities_arrays(body.cx, body.cy, heading, cells.fault_x, cells.fault_y, cells.strength,
                                               cells.noise, self._normals(cells, k))
        walls, bearings = sensing.equipment_walls_arrays(body.cx, body.cy, heading, cells.walls_ax, cells.walls_ay,
                                                         cells.walls_bx, cells.walls_by, cells.walls_present)
        boundary = np.maximum(0.0, walls.min(axis=1) - cells.margin)  # sensing.nearest_equipment's boundary_distance
        vx, vy, centre_distance, clearance, bearing_obs, ox, oy = seen
        return Sensed(t, self.rows, body.cx, body.cy, cells.profiles.length, cells.profiles.width, heading,
                      speed * body.cos, speed * body.sin, sensing.normalised_arrays(raw), boundary, walls, bearings,
                      cells.obstacles_present, cells.name_rank, ox, oy, vx, vy, cells.radius, centre_distance,
                      clearance, bearing_obs)

    # -- the run ---------------------------------------------------------------------------
    def run(self) -> None:
        cells = self.cells
        body = self._body(cells)
        seen, equipment = self._around(cells, body, 0.0)
        self.min_equipment[:] = equipment
        self.min_obstacles[:] = np.where(cells.obstacles_present, seen[3], np.inf)
        step = cells.step
        k = 0
        while self.rows.size:
            t = 0.0 if k == 0 else k * step
            acceleration, steering, decisions = self.controller.decide(self._sense(cells, body, seen, t, k))
            acceleration, steering = limit_arrays(cells.profiles, acceleration, steering)
            x, y, heading, speed, wheel = self.state
            self.recorder.record(k, self.rows, {"x": body.cx, "y": body.cy, "heading": heading, "speed": speed,
                                                "steering": wheel, "acceleration_cmd": acceleration,
                                                "steering_cmd": steering}, decisions)
            before = self.state
            self.state, path = advance_arrays(cells.profiles, self.state, acceleration, steering, self.plan, cells.decay)
            k += 1
            t0, t = t, k * step
            previous = seen[3]
            body = self._body(cells)
            seen, equipment = self._around(cells, body, t)
            rows = self.rows
            gaps = self._between_samples(cells, before, path, t0, previous, seen[3])
            self.min_equipment[rows] = np.minimum(self.min_equipment[rows], equipment)
            self.min_obstacles[rows] = np.minimum(self.min_obstacles[rows], gaps)
            ended = self._ends(cells, body, equipment, gaps, t, k)
            if ended.any():
                keep = ~ended
                self.rows = rows[keep]
                cells = cells.take(keep)
                self.state = tuple(v[keep] for v in self.state)
                body = geometry.Rectangles(*(getattr(body, f)[keep] for f in body.__dataclass_fields__))
                seen = tuple(v[keep] for v in seen)

    def _between_samples(self, cells: CellArrays, before, path, t0: float, previous: np.ndarray,
                         sampled: np.ndarray) -> np.ndarray:
        """The sampled obstacle clearances, swept where a contact could have fallen between
        two samples (:mod:`.contact`; the same test and sweep as the one-robot runner)."""
        travel = contact.travel_bound_arrays(cells.reach, cells.profiles.wheelbase, before[3], self.state[3],
                                             before[4], self.state[4], cells.step)
        gaps = np.where(cells.obstacles_present, sampled, np.inf)
        flagged = cells.obstacles_present & contact.contact_possible(previous, sampled, cells.obstacle_speed,
                                                                     travel[:, None], cells.step)
        for j, m in zip(*np.nonzero(flagged)):
            w = self.worlds[int(self.rows[j])]
            poses = list(zip(path[0][j].tolist(), path[1][j].tolist(), path[2][j].tolist()))
            swept = contact.swept_clearance(w.profile, poses, t0, self.plan.times[::2], w.obstacles[m])
            gaps[j, m] = min(gaps[j, m], swept)
        return gaps

    def _ends(self, cells: CellArrays, body, equipment, gaps, t: float, k: int) -> np.ndarray:
        """Which running worlds end after step k: the one-robot runner's contact record and
        stop clocks (:func:`~.runner.contact_of`, :class:`~.runner.EndWatch`), called for the
        worlds where they can change anything (a contact; a robot stopped, or just moving
        again after a stop); every other world's clocks stay as they are, reset."""
        rows = self.rows
        collision = (equipment <= 0.0) | (gaps <= 0.0).any(axis=1)
        stopped = self.state[3] < cells.stopped_speed
        ended = k >= cells.n_steps
        for j in np.flatnonzero(collision | ((stopped | self.dirty[rows]) & ~collision)):
            n = int(rows[j])
            w = self.worlds[n]
            view = _WorldView(w, t, Robot(w.profile, RobotState(*(float(v[j]) for v in self.state))))
            if collision[j]:
                self.contacts[n] = contact_of(view, float(equipment[j]),
                                              {o.name: float(gaps[j, m]) for m, o in enumerate(w.obstacles)})
                ended[j] = True
                continue
            watch = self.watches[n]
            if watch.update(view) is not None:
                ended[j] = True
            self.dirty[n] = watch.stopped_since is not None or watch.idle_since is not None or bool(watch.in_the_way)
        if not ended.any():
            return ended
        fx = body.cx + body.half_length * body.cos
        fy = body.cy + body.half_length * body.sin
        dx, dy = fx - cells.fault_x, fy - cells.fault_y
        distance = np.sqrt(dx * dx + dy * dy)
        for j in np.flatnonzero(ended):
            n = int(rows[j])
            watch = self.watches[n]
            self.outcome[n] = "collision" if self.contacts[n] is not None else watch.outcome or watch.at_time_limit()
            self.steps[n] = k
            self.final[n] = (RobotState(*(float(v[j]) for v in self.state)), float(distance[j]), t)
        return ended

    # -- results -------------------------------------------------------------------------
    def results(self) -> list[RunResult]:
        out = []
        for n, w in enumerate(self.worlds):
            state, distance, duration = self.final[n]
            steps = int(self.steps[n])
            samples = self.recorder.samples(w, n, steps)
            codes = self.recorder.mode[:steps, n]
            paths = ({o.name: [o.position(0.0 if k == 0 else k * w.step) for k in range(steps + 1)] for o in w.obstacles}
                     if self.recorder.keep else {})  # with the samples only: drawing needs both
            result = LockstepResult(
                world=w, outcome=self.outcome[n], samples=samples, obstacle_paths=paths,  # type: ignore[arg-type]
                min_obstacle_clearance={o.name: float(self.min_obstacles[n, m]) for m, o in enumerate(w.obstacles)},
                min_equipment_clearance=float(self.min_equipment[n]), final_fault_distance=distance,
                duration=duration, steps=steps, mode_switches=int(np.count_nonzero(codes[1:] != codes[:-1])),
                robot=Robot(w.profile, state), hierarchy=self.controller.h, contact=self.contacts[n],
                time_waiting=self.watches[n].time_waiting, in_the_way_at_end=self.watches[n].in_the_way,
            )
            result.metrics = metrics_of(result)
            out.append(result)
        return out
