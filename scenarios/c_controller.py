"""The generated C controller in the loop (``controller: {kind: c}`` in a scenario file).

Generates the hierarchy's C (:mod:`.codegen_controller`), builds it once with the
system's C compiler into the cache (``fuzzyspec.codegen.compiler``) and calls its
``step`` through ctypes; ``decide`` returns what :class:`.controller.HierarchicalController`
returns, so the runner, the logs and the plots do not know the difference.
"""

from __future__ import annotations

import ctypes

from fuzzyspec.codegen.c_text import Precision
from fuzzyspec.codegen.compiler import shared_library
from fuzzyspec.errors import EvaluationError

from .codegen_controller import DEFAULT_MAX_OBSTACLES, MAX_WALLS, MODES, generate_controller
from .controller import AVOID_DYNAMIC, AVOID_STATIC, NAVIGATION, Decision, ObstacleAssessment
from .hierarchy import ROLES, Hierarchy
from .robot import Command
from .sensing import MICROPHONES, Perception

_MODE_NAMES = dict(zip(range(len(MODES)), (NAVIGATION, AVOID_STATIC, AVOID_DYNAMIC)))
_STEP_ERRORS = {1: "too many obstacles", 2: "an obstacle id out of range or given twice", 3: "too many equipment walls"}


def _structures(real: type, max_obstacles: int) -> tuple[type, type]:
    """dr.h's perception and decision, field for field."""
    class Obstacle(ctypes.Structure):
        _fields_ = [("velocity_x", real), ("velocity_y", real), ("position_x", real), ("position_y", real),
                    ("radius", real), ("centre_distance", real), ("clearance", real), ("bearing", real),
                    ("id", ctypes.c_int)]

    class Wall(ctypes.Structure):
        _fields_ = [("distance", real), ("bearing", real)]

    class Perception_(ctypes.Structure):
        _fields_ = [("t", real), ("centre_x", real), ("centre_y", real), ("length", real), ("width", real),
                    ("heading", real), ("velocity_x", real), ("velocity_y", real),
                    ("intensity", real * len(MICROPHONES)), ("equipment_distance", real),
                    ("equipment_bearing", real), ("boundary_distance", real),
                    ("n_walls", ctypes.c_int), ("wall", Wall * MAX_WALLS),
                    ("n_obstacles", ctypes.c_int), ("obstacle", Obstacle * max_obstacles)]

    class Assessment(ctypes.Structure):
        _fields_ = [("moving", ctypes.c_int), ("distance", real), ("safety_radius", real), ("breached", real),
                    ("theta_obs", real), ("theta_obs_v", real), ("trend", real), ("block", real), ("urgency", real),
                    ("dodge", real), ("carry_on", real), ("give_way", ctypes.c_int)]

    class Decision_(ctypes.Structure):
        _fields_ = [("mode", ctypes.c_int), ("priority", ctypes.c_int), ("theta_fault", real), ("theta_boundary", real),
                    ("d_boundary", real), ("delta_theta", real), ("necessity", real), ("steering_deg", real),
                    ("steering", real), ("traction", real), ("mode_traction", real),
                    ("assessment", Assessment * max_obstacles)]

    return Perception_, Decision_


class CController:
    def __init__(self, hierarchy: Hierarchy, *, precision: Precision = "double",
                 max_obstacles: int = DEFAULT_MAX_OBSTACLES):
        self.h = hierarchy
        self.code = generate_controller(hierarchy, precision=precision, max_obstacles=max_obstacles)
        self.library_path = shared_library(self.code.files)
        self._lib = ctypes.CDLL(str(self.library_path))
        real = ctypes.c_float if precision == "float" else ctypes.c_double
        self.Perception, self.Decision = _structures(real, max_obstacles)
        p = self.code.prefix
        # The state (the switching hysteresis, the dodge sides, the held outputs) as bytes, its
        # size from the C; doubles, so that it is aligned as the struct needs.
        size = getattr(self._lib, f"{p}_state_size")
        size.restype = ctypes.c_uint
        self._state = (ctypes.c_double * (-(-size() // ctypes.sizeof(ctypes.c_double))))()
        self._step = getattr(self._lib, f"{p}_step")
        self._step.argtypes = [ctypes.c_void_p, ctypes.POINTER(self.Perception), ctypes.POINTER(self.Decision)]
        self._step.restype = ctypes.c_int
        getattr(self._lib, f"{p}_init")(ctypes.byref(self._state))
        self._p = self.Perception()
        self._d = self.Decision()
        self.max_obstacles = max_obstacles

    def decide(self, p: Perception) -> tuple[Command, Decision]:
        c = self._p
        c.t = p.t
        c.centre_x, c.centre_y = p.centre
        c.length, c.width = p.footprint
        c.heading = p.heading
        c.velocity_x, c.velocity_y = p.velocity
        for k, m in enumerate(MICROPHONES):
            c.intensity[k] = p.intensities[m]
        c.equipment_distance = p.equipment.distance
        c.equipment_bearing = p.equipment.bearing
        c.boundary_distance = p.equipment.boundary_distance
        if len(p.equipment.walls) > MAX_WALLS:
            raise EvaluationError(f"the C controller takes at most {MAX_WALLS} equipment walls, "
                                  f"the world has {len(p.equipment.walls)}")
        c.n_walls = len(p.equipment.walls)
        for k, w in enumerate(p.equipment.walls):
            c.wall[k].distance, c.wall[k].bearing = w.distance, w.bearing
        if len(p.obstacles) > self.max_obstacles:
            raise EvaluationError(f"the C controller was built for at most {self.max_obstacles} obstacles, "
                                  f"the world has {len(p.obstacles)}")
        c.n_obstacles = len(p.obstacles)
        rank = {name: k for k, name in enumerate(sorted(o.name for o in p.obstacles))}
        for k, o in enumerate(p.obstacles):
            slot = c.obstacle[k]
            slot.velocity_x, slot.velocity_y = o.velocity
            slot.position_x, slot.position_y = o.position
            slot.radius = o.radius
            slot.centre_distance, slot.clearance, slot.bearing = o.centre_distance, o.clearance, o.bearing
            slot.id = rank[o.name]
        code = self._step(ctypes.byref(self._state), ctypes.byref(c), ctypes.byref(self._d))
        if code:
            raise EvaluationError(self._error(code))
        return self._result(p)

    def _error(self, code: int) -> str:
        role = code >> 12
        if role == 0:
            return f"C controller: error {code} ({_STEP_ERRORS.get(code, 'unknown')})"
        return f"C controller: rule file '{ROLES[role - 1]}' returned error code {code & 4095}"

    def _result(self, p: Perception) -> tuple[Command, Decision]:
        d = self._d
        assessments = tuple(
            ObstacleAssessment(o.name, bool(a.moving), a.distance, a.safety_radius, a.breached, a.theta_obs,
                               a.theta_obs_v, a.trend, a.block, a.urgency, a.dodge, a.carry_on, bool(a.give_way))
            for o, a in zip(p.obstacles, d.assessment))
        decision = Decision(
            mode=_MODE_NAMES[d.mode], theta_fault=d.theta_fault, theta_boundary=d.theta_boundary,
            d_boundary=d.d_boundary, delta_theta=d.delta_theta,
            priority=p.obstacles[d.priority].name if d.priority >= 0 else None,
            necessity=d.necessity, assessments=assessments, steering_deg=d.steering_deg, traction=d.traction,
            mode_traction=d.mode_traction)
        return Command(acceleration=d.traction, steering=d.steering), decision


