"""The MPC baseline the paper compares against (Section 6.3): a bicycle-model model
predictive controller with the same interface as the hierarchical fuzzy controller.

Per step it solves, warm-started from the previous solution shifted by one step,

    min  Σ_k  |front_k − goal|² + w_v (v_k − v_ref,k)² + w_a a_k² + w_δ δ_k²   (+ terminal ×10)
    s.t. kinematic bicycle (rear axle, Euler, step 0.05 s, horizon 10), v in [0, v_max],
         footprint clearance to every obstacle ≥ OBSTACLE_CLEARANCE_M (obstacles moving
         at their sensed velocity), to every equipment wall ≥ EQUIPMENT_CLEARANCE_M,
         a and δ within the robot's limits,

with scipy's SLSQP stopped after 3 iterations (the real-time budget the paper gives
its MPC). The footprint is covered by two discs. Unlike the fuzzy controller the MPC
is told the robot's pose and the fault's position (an MPC needs a model and a goal;
the fuzzy controller only hears the fault). The goal is the point GOAL_OFFSET_M in
front of the fault, off its wall.

Needs scipy (``pip install 'fuzzy-diag[mpc]'``).
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from .controller import Decision
from .robot import Command, Robot
from .sensing import Perception
from .world import World

MPC = "mpc"
STEP_S = 0.05
HORIZON = 10
ITERATIONS = 3
OBSTACLE_CLEARANCE_M = 0.10   # the paper's fuzzy runs keep 0.13–0.17 m; a hard floor here
EQUIPMENT_CLEARANCE_M = 0.05
GOAL_OFFSET_M = 0.10
CRUISE_MPS = 0.10             # the fuzzy controller's cruise speed (docs/controller-contract.md)
W_SPEED, W_ACCEL, W_STEER, W_TERMINAL = 4.0, 0.05, 0.02, 10.0


class MPCController:
    def __init__(self, world: World, robot: Callable[[], Robot], *, horizon: int = HORIZON,
                 step: float = STEP_S, iterations: int = ITERATIONS):
        from scipy.optimize import minimize  # the optional dependency, imported where it is needed

        self._minimize = minimize
        self.world = world
        self.robot = robot
        self.horizon, self.step, self.iterations = horizon, step, iterations
        p = world.profile
        self.wheelbase, self.tau, self.v_max = p.wheelbase_m, p.drag_time_constant_s, p.max_speed_mps
        self.half_length = p.length_m / 2.0
        self.disc_offsets = (p.wheelbase_m / 2.0 - p.length_m / 4.0, p.wheelbase_m / 2.0 + p.length_m / 4.0)
        self.disc_radius = math.hypot(p.length_m / 4.0, p.width_m / 2.0)
        self.bounds = [(-p.max_braking_mps2, p.max_acceleration_mps2)] * horizon + \
                      [(-p.max_steering_rad, p.max_steering_rad)] * horizon
        self.goal = goal_point(world)
        self.walls = [(w.a, w.b) for w in world.equipment]
        self.plan = np.zeros(2 * horizon)

    @classmethod
    def for_simulation(cls, sim) -> "MPCController":
        return cls(sim.world, lambda: sim.robot)

    # -- one step --------------------------------------------------------------------------
    def decide(self, p: Perception) -> tuple[Command, Decision]:
        s = self.robot().state
        start = (s.x, s.y, s.heading, s.speed)
        obstacles = [(o.position, o.velocity, o.radius) for o in p.obstacles]
        guess = np.concatenate([self.plan[1:self.horizon], self.plan[self.horizon - 1:self.horizon],
                                self.plan[self.horizon + 1:], self.plan[-1:]])
        result = self._minimize(
            lambda u: self._cost(start, u), guess, method="SLSQP", bounds=self.bounds,
            constraints=[{"type": "ineq", "fun": lambda u: self._clearances(start, u, obstacles)}],
            options={"maxiter": self.iterations},
        )
        self.plan = np.clip(result.x, [b[0] for b in self.bounds], [b[1] for b in self.bounds])
        a, delta = float(self.plan[0]), float(self.plan[self.horizon])
        return Command(acceleration=a, steering=delta), self._decision(p, start, a, delta)

    # -- the model -------------------------------------------------------------------------
    def rollout(self, start: tuple[float, float, float, float], u: np.ndarray) -> list[tuple[float, float, float, float]]:
        """Rear-axle states after each of the horizon's steps."""
        x, y, th, v = start
        dt, n = self.step, self.horizon
        states = []
        for k in range(n):
            a, delta = u[k], u[n + k]
            x += v * math.cos(th) * dt
            y += v * math.sin(th) * dt
            th += v * math.tan(delta) / self.wheelbase * dt
            v = min(max(v + (a - v / self.tau) * dt, 0.0), self.v_max)
            states.append((x, y, th, v))
        return states

    def _front(self, x: float, y: float, th: float) -> tuple[float, float]:
        ahead = self.wheelbase / 2.0 + self.half_length
        return x + ahead * math.cos(th), y + ahead * math.sin(th)

    def _cost(self, start, u: np.ndarray) -> float:
        gx, gy = self.goal
        total = 0.0
        states = self.rollout(start, u)
        for k, (x, y, th, v) in enumerate(states):
            fx, fy = self._front(x, y, th)
            d2 = (fx - gx) ** 2 + (fy - gy) ** 2
            v_ref = CRUISE_MPS * min(1.0, math.sqrt(d2) / 0.3)  # slow down over the last 0.3 m
            weight = W_TERMINAL if k == len(states) - 1 else 1.0
            total += weight * d2 + W_SPEED * (v - v_ref) ** 2
        n = self.horizon
        return total + W_ACCEL * float(np.dot(u[:n], u[:n])) + W_STEER * float(np.dot(u[n:], u[n:]))

    def _clearances(self, start, u: np.ndarray, obstacles) -> np.ndarray:
        """Every (step, disc, obstacle or wall) clearance minus its floor; ≥ 0 is feasible."""
        out = []
        r = self.disc_radius
        for k, (x, y, th, _) in enumerate(self.rollout(start, u), start=1):
            t = k * self.step
            c, s_ = math.cos(th), math.sin(th)
            for offset in self.disc_offsets:
                dx, dy = x + offset * c, y + offset * s_
                for (ox, oy), (vx, vy), radius in obstacles:
                    out.append(math.hypot(dx - (ox + vx * t), dy - (oy + vy * t)) - radius - r - OBSTACLE_CLEARANCE_M)
                for a, b in self.walls:
                    out.append(_segment_distance(dx, dy, a, b) - r - EQUIPMENT_CLEARANCE_M)
        return np.array(out) if out else np.zeros(1)

    def _decision(self, p: Perception, start, a: float, delta: float) -> Decision:
        x, y, th, _ = start
        fx, fy = self._front(x, y, th)
        bearing = math.degrees(math.atan2(self.goal[1] - fy, self.goal[0] - fx) - th)
        bearing = (bearing + 180.0) % 360.0 - 180.0
        return Decision(mode=MPC, theta_fault=bearing, theta_boundary=math.degrees(p.equipment.bearing),
                        d_boundary=p.equipment.boundary_distance, delta_theta=0.0, priority=None, necessity=0.0,
                        assessments=(), steering_deg=math.degrees(delta), traction=a)


def goal_point(world: World) -> tuple[float, float]:
    """GOAL_OFFSET_M from the fault, straight off the equipment wall it is on, into the cell."""
    fx, fy = world.fault
    best = min(world.equipment, key=lambda w: _segment_distance(fx, fy, w.a, w.b))
    (ax, ay), (bx, by) = best.a, best.b
    nx, ny = -(by - ay), bx - ax
    norm = math.hypot(nx, ny)
    nx, ny = nx / norm, ny / norm
    cx, cy = world.width / 2.0, world.height / 2.0
    if (cx - fx) * nx + (cy - fy) * ny < 0:  # point the normal into the cell
        nx, ny = -nx, -ny
    return fx + GOAL_OFFSET_M * nx, fy + GOAL_OFFSET_M * ny


def _segment_distance(px: float, py: float, a: tuple[float, float], b: tuple[float, float]) -> float:
    (ax, ay), (bx, by) = a, b
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else min(max(((px - ax) * dx + (py - ay) * dy) / length2, 0.0), 1.0)
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))
