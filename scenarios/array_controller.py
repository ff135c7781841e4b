"""The hierarchical controller of :mod:`.controller` for N robots at once.

The same decisions, over arrays: every rule file is evaluated once per step for all the
robots (or robot–obstacle pairs) that need it, and the mode is a per-robot mask. The
crisp formulas are :mod:`.preprocessing`'s own wherever they are plain arithmetic (they
take arrays as they take floats); the few that call ``math`` are restated here with
numpy's functions of the same rounding. tests/test_lockstep.py holds this controller to
:class:`~.controller.HierarchicalController` decision for decision, through the
lockstep runner, on every Section 6 scenario and on generated worlds: a change to one
that is not made to the other fails there.

The controller's state (the switching mode and since when, the dodge side committed per
robot and obstacle) is kept per robot, indexed by the robot's slot in its batch
(``Sensed.rows``), so that robots can leave the batch without moving anyone's memory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import preprocessing as pre
from .controller import AVOID_DYNAMIC, AVOID_STATIC, NAVIGATION, Decision, HierarchicalController, ObstacleAssessment
from .hierarchy import Hierarchy
from .sensing import MICROPHONES

MODES = (NAVIGATION, AVOID_STATIC, AVOID_DYNAMIC)   # mode codes 0, 1, 2
NAV, STATIC, DYNAMIC = range(3)
SCALAR_UP_TO = 8  # points below which a rule file is evaluated point by point (measured crossover: 8–16)
CLEARANCE_SAMPLES = 41  # preprocessing.predicted_clearance_m's default
HYPOT_CANDIDATE_M = 1e-9  # np.hypot and math.hypot differ by an ulp at most (~1e-15 m here): far more than enough


@dataclass
class Sensed:
    """What N robots perceive at one instant (the arrays of :class:`~.sensing.Perception`)."""

    t: float                       # the instant (s): the switching dwell
    rows: np.ndarray               # (N,) each robot's slot in the batch: its place in the controller's memory
    centre_x: np.ndarray           # (N,) own footprint centre, world
    centre_y: np.ndarray
    footprint_length: np.ndarray   # (N,)
    footprint_width: np.ndarray
    heading: np.ndarray            # (N,) own heading, world
    velocity_x: np.ndarray         # (N,) own velocity, world
    velocity_y: np.ndarray
    intensities: np.ndarray        # (N, 16) normalised, contract order
    boundary_distance: np.ndarray  # (N,) to the protection boundary
    wall_distance: np.ndarray      # (N, W) centre to each equipment wall, equipment order; +inf for padding
    wall_bearing: np.ndarray       # (N, W) rad, robot frame
    present: np.ndarray            # (N, M) obstacle slots that hold an obstacle
    name_rank: np.ndarray          # (N, M) order of the obstacles' names (priority ties)
    obstacle_x: np.ndarray         # (N, M) world position
    obstacle_y: np.ndarray
    obstacle_vx: np.ndarray        # (N, M) world velocity
    obstacle_vy: np.ndarray
    obstacle_radius: np.ndarray    # (N, M)
    centre_distance: np.ndarray    # (N, M)
    clearance: np.ndarray          # (N, M) footprint to obstacle surface
    obstacle_bearing: np.ndarray   # (N, M) rad, robot frame


@dataclass
class Decisions:
    """:class:`~.controller.Decision` for N robots; obstacle fields are (N, M)."""

    mode: np.ndarray               # (N,) codes into MODES
    theta_fault: np.ndarray
    theta_boundary: np.ndarray
    d_boundary: np.ndarray
    delta_theta: np.ndarray
    priority: np.ndarray           # (N,) obstacle slot, −1 for none
    necessity: np.ndarray
    steering_deg: np.ndarray       # after equipment protection
    traction: np.ndarray
    mode_traction: np.ndarray      # the mode's controller's, before protection
    moving: np.ndarray
    distance: np.ndarray
    safety_radius: np.ndarray
    breached: np.ndarray
    theta_obs: np.ndarray
    theta_obs_v: np.ndarray
    trend: np.ndarray
    block: np.ndarray
    urgency: np.ndarray
    dodge: np.ndarray
    carry_on: np.ndarray
    give_way: np.ndarray

    # ObstacleAssessment's fields after its name, in its order
    OBSTACLE_FIELDS = ("moving", "distance", "safety_radius", "breached", "theta_obs", "theta_obs_v", "trend",
                       "block", "urgency", "dodge", "carry_on", "give_way")

    def decision(self, n: int, names: tuple[str, ...]) -> Decision:
        """Robot ``n``'s decision as the one-robot controller's object (``names``: its obstacles)."""
        columns = [getattr(self, f)[n, :len(names)].tolist() for f in self.OBSTACLE_FIELDS]
        assessments = tuple(ObstacleAssessment(name, *values) for name, *values in zip(names, *columns))
        p = int(self.priority[n])
        return Decision(MODES[int(self.mode[n])], float(self.theta_fault[n]), float(self.theta_boundary[n]),
                        float(self.d_boundary[n]), float(self.delta_theta[n]), names[p] if p >= 0 else None,
                        float(self.necessity[n]), assessments, float(self.steering_deg[n]), float(self.traction[n]),
                        float(self.mode_traction[n]))


class ArrayController:
    def __init__(self, hierarchy: Hierarchy, n_robots: int, n_obstacles: int):
        self.h = hierarchy
        self.systems = hierarchy.systems
        self.r_safe_static = HierarchicalController(hierarchy).r_safe_static
        # HierarchicalController's state, per robot slot: the mode, since when (nan: not
        # yet), and the side of each moving obstacle's path chosen (+1/−1, 0: none)
        self.mode = np.full(n_robots, NAV)
        self.since = np.full(n_robots, np.nan)
        self.sides = np.zeros((n_robots, n_obstacles), dtype=np.int8)
        self.pass_sides = np.zeros((n_robots, n_obstacles), dtype=np.int8)  # still obstacles' (0: none)
        self.steering_prev = np.zeros(n_robots)  # the last command's steering (deg), per robot slot
        tc = hierarchy.spec.turn_check
        self.turn_samples = pre.turn_samples(tc.max_turn_deg, tc.step_deg)
        self.turn_cos, self.turn_sin = np.array(self.turn_samples).T

    def decide(self, p: Sensed) -> tuple[np.ndarray, np.ndarray, Decisions]:
        """Commanded acceleration and wheel angle (rad), and the decisions behind them."""
        n = len(p.heading)
        theta_fault = self._run("fault_azimuth", {"I_" + m: p.intensities[:, j] for j, m in enumerate(MICROPHONES)},
                                n)["theta_fault"]
        theta_boundary = self._equipment_bearing(p)
        nav = {"theta_fault": theta_fault, "theta_boundary": theta_boundary,
               "delta_theta": pre.delta_theta_deg(theta_fault, theta_boundary), "d_boundary": p.boundary_distance,
               "steering_prev": self.steering_prev[p.rows]}
        o = self._assess(p, nav)
        priority, necessity = self._choose(o, p)
        rows = np.arange(n)
        slot = np.maximum(priority, 0)
        mode = self._switch(p, priority, necessity, o["moving"][rows, slot], self._escape(p, o, priority, slot),
                            o["carry_on"][rows, slot])
        chosen = {k: o[k][rows, slot] for k in ("breached", "theta_obs", "theta_obs_v")}
        chosen["theta_dodge"] = o["dodge"][rows, slot]
        chosen["pass_side"] = self._pass_side(p, nav, o, slot, mode == STATIC)
        chosen["turn_clearance"] = self._turn_clearance(p, o, slot, mode == STATIC)
        giving_way = np.where((o["give_way"] & p.present).any(axis=1), 1.0, 0.0)  # navigation's and static avoidance's
        chosen["give_way"] = np.where(mode == STATIC, giving_way, 0.0)
        steering, traction = np.zeros(n), np.zeros(n)
        for code, role in ((NAV, "navigation"), (STATIC, "static_avoidance"), (DYNAMIC, "dynamic_avoidance")):
            mine = np.flatnonzero(mode == code)
            if mine.size == 0:
                continue
            values = {k: v[mine] for k, v in nav.items()}
            if code == NAV:
                values["give_way"] = giving_way[mine]
            else:
                values.update({k: v[mine] for k, v in chosen.items()})
            out = self._run(role, values, mine.size)
            steering[mine], traction[mine] = out["steering"], out["traction"]
        guarded = self._run("equipment_protection", dict(nav, steering_in=steering, traction_in=traction,
                                                         theta_obs=np.where(mode == NAV, 180.0, chosen["theta_obs"])), n)
        self.steering_prev[p.rows] = guarded["steering"]
        decisions = Decisions(mode, theta_fault, theta_boundary, nav["d_boundary"], nav["delta_theta"], priority,
                              necessity, guarded["steering"], guarded["traction"], traction, **o)
        return guarded["traction"], np.radians(guarded["steering"]), decisions

    def _equipment_bearing(self, p: Sensed) -> np.ndarray:
        """:func:`preprocessing.equipment_bearing_deg` for N robots. The walls are taken
        nearest first, equals in equipment order, as the one-robot sensing lists them:
        the blend then sums in the same order, to the same bits."""
        order = np.argsort(p.wall_distance, axis=1, kind="stable")
        d = np.take_along_axis(p.wall_distance, order, axis=1)
        bearing = np.degrees(np.take_along_axis(p.wall_bearing, order, axis=1))
        blend = self.h.spec.equipment.bearing_blend_m
        if blend <= 0.0:
            return bearing[:, 0]
        nearest = d[:, 0]
        sx, sy = np.zeros(len(d)), np.zeros(len(d))
        for k in range(d.shape[1]):
            real = np.isfinite(d[:, k])
            w = np.exp(-(np.where(real, d[:, k], nearest) - nearest) / blend)
            b = np.radians(bearing[:, k])
            sx = np.where(real, sx + w * np.cos(b), sx)
            sy = np.where(real, sy + w * np.sin(b), sy)
        return np.degrees(np.arctan2(sy, sx))

    def _assess(self, p: Sensed, nav: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """:meth:`HierarchicalController.obstacle_inputs` for every (robot, obstacle) slot."""
        s, sw, mo = self.h.safety, self.h.switching, self.h.spec.moving_obstacles
        vx, vy = p.obstacle_vx, p.obstacle_vy
        moving = np.sqrt(vx * vx + vy * vy) >= sw.moving_speed_threshold_mps
        distance = p.clearance if s.distance == "clearance" else p.centre_distance
        theta_obs = np.degrees(p.obstacle_bearing)
        rx, ry = vx - p.velocity_x[:, None], vy - p.velocity_y[:, None]
        v_rel = np.sqrt(rx * rx + ry * ry)
        radius = np.where(moving, pre.dynamic_safety_radius_m(self.r_safe_static, s.k_s, v_rel, s.a_max_mps2),
                          self.r_safe_static)
        intended = (s.v_max_mps * np.cos(p.heading), s.v_max_mps * np.sin(p.heading))
        own = intended if mo.relative_to == "intended_motion" else (p.velocity_x, p.velocity_y)
        heading = p.heading[:, None]
        theta_rel_v = _direction_deg(vx - own[0][:, None], vy - own[1][:, None], heading)
        trend = np.where(moving, pre.dynamic_trend_deg(theta_rel_v, theta_obs), pre.static_trend_deg(theta_obs))
        theta_obs_v = np.where(moving, _direction_deg(vx, vy, heading), 0.0)
        block = pre.block_angle_deg(nav["theta_fault"][:, None], theta_obs)
        if mo.block == "collision_course":
            block = np.where(moving, pre.collision_course_deg(trend), block)
        breached = np.maximum(0.0, distance) / radius
        dodge, carry_on, give_way = self._dodge(p, nav, moving & p.present, intended)
        urgency = np.zeros(breached.shape)
        pairs = np.nonzero(p.present)
        if pairs[0].size:
            urgency[pairs] = self._run("urgency", {"breached": breached[pairs], "trend": trend[pairs],
                                                   "block": block[pairs]}, pairs[0].size)["urgency"]
        return {"moving": moving, "distance": distance, "safety_radius": radius, "breached": breached,
                "theta_obs": theta_obs, "theta_obs_v": theta_obs_v, "trend": trend, "block": block, "urgency": urgency,
                "dodge": dodge, "carry_on": carry_on, "give_way": give_way}

    def _dodge(self, p: Sensed, nav: dict[str, np.ndarray], moving: np.ndarray,
               intended: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        """:func:`preprocessing.dodge_direction_deg` for every moving (robot, obstacle) pair
        (0 elsewhere), each robot's committed sides read and updated as the controller does,
        the carry-on prediction (ObstacleAssessment.carry_on; inf where still) and give_way."""
        mo = self.h.spec.moving_obstacles
        dodge, carry_on = np.zeros(moving.shape), np.full(moving.shape, np.inf)
        give_way = np.zeros(moving.shape, dtype=bool)
        r, m = np.nonzero(moving)
        if r.size == 0:
            return dodge, carry_on, give_way
        heading = p.heading[r]
        px, py = p.centre_x[r] - p.obstacle_x[r, m], p.centre_y[r] - p.obstacle_y[r, m]
        ovx, ovy = p.obstacle_vx[r, m], p.obstacle_vy[r, m]
        go_x, go_y = ovx - intended[0][r], ovy - intended[1][r]
        shape = (p.obstacle_radius[r, m], p.footprint_length[r], p.footprint_width[r], mo.dodge_horizon_s)
        go = _predicted_clearance(px, py, go_x, go_y, heading, *shape)
        stand = _predicted_clearance(px, py, ovx, ovy, heading, *shape)
        needed = mo.dodge_clearance_m
        stop = (go < needed) & ((stand >= needed) | (stand > np.maximum(go, 0.0)))
        ux, uy = np.where(stop, ovx, go_x), np.where(stop, ovy, go_y)
        speed = _math_hypot(ux, uy)
        still = speed < 1e-9
        committed = self.sides[p.rows[r], m]
        with np.errstate(invalid="ignore", divide="ignore"):
            miss = (ux * py - uy * px) / speed
        left = pre.wrap_deg(np.degrees(np.arctan2(ux, -uy) - heading))
        right = pre.wrap_deg(left + 180.0)
        side = np.where(np.abs(miss) > mo.dodge_tie_m, np.where(miss > 0, 1, -1), committed).astype(np.int8)
        wall_near = nav["d_boundary"][r] < mo.dodge_wall_near_m
        for j in np.flatnonzero((side == 0) & ~still):  # a tie and no side yet: rare, point by point
            k = r[j]
            ways = {1: float(left[j]), -1: float(right[j])}
            side[j] = max(ways, key=lambda w: pre._dodge_preference(ways[w], float(nav["theta_fault"][k]),
                                                                    float(nav["theta_boundary"][k]), bool(wall_near[j])))
        way = np.where(still, pre.wrap_deg(np.degrees(np.arctan2(py, px) - heading)), np.where(side == 1, left, right))
        dodge[r, m] = _dodge_clear_of_equipment(way, nav["theta_boundary"][r], wall_near, go, stand, needed)
        self.sides[p.rows[r], m] = np.where(still, np.where(committed != 0, committed, 1), side)
        # HierarchicalController._carry_on: at v_max and as now, each while closing
        now_x, now_y = ovx - p.velocity_x[r], ovy - p.velocity_y[r]
        now = _predicted_clearance(px, py, now_x, now_y, heading, *shape)
        carry_on[r, m] = np.minimum(np.where(px * go_x + py * go_y > 0.0, go, np.inf),
                                    np.where(px * now_x + py * now_y > 0.0, now, np.inf))
        closing = px * ovx + py * ovy  # HierarchicalController._give_way
        give_way[r, m] = (self._on_course(carry_on[r, m]) & (stand >= mo.dodge_clearance_m)
                          & (0.0 < closing) & (closing < mo.dodge_horizon_s * (ovx * ovx + ovy * ovy)))
        return dodge, carry_on, give_way

    def _pass_side(self, p: Sensed, nav: dict[str, np.ndarray], o: dict[str, np.ndarray], slot: np.ndarray,
                   avoiding: np.ndarray) -> np.ndarray:
        """:meth:`HierarchicalController._pass_side` for the robots avoiding a still obstacle:
        the side committed, else chosen now by the one-robot function (few robots choose in a step)."""
        side = self.pass_sides[p.rows, slot].astype(float)
        for k in np.flatnonzero(avoiding & (side == 0)):
            walls = [(float(d), math.degrees(float(b))) for d, b in zip(p.wall_distance[k], p.wall_bearing[k])
                     if math.isfinite(d)]
            m = int(slot[k])
            chosen = pre.static_pass_side(float(o["theta_obs"][k, m]), float(nav["theta_fault"][k]),
                                          float(p.centre_distance[k, m]), float(p.obstacle_radius[k, m]), walls,
                                          half_width_m=float(p.footprint_width[k]) / 2.0,
                                          half_length_m=float(p.footprint_length[k]) / 2.0,
                                          protection_margin_m=self.h.spec.equipment.protection_margin_m,
                                          turn_clearance_m=(self._swept(p, k, m, 1), self._swept(p, k, m, -1)))
            self.pass_sides[p.rows[k], m] = chosen
            side[k] = chosen
        return np.where(avoiding, side, 0.0)

    def _swept(self, p: Sensed, k: int, m: int, side: int) -> float:
        """Robot k's full-lock turn toward ``side`` past obstacle m, by the one-robot function."""
        tc = self.h.spec.turn_check
        apart = (float(p.centre_x[k] - p.obstacle_x[k, m]), float(p.centre_y[k] - p.obstacle_y[k, m]))
        return pre.swept_turn_clearance_m(apart, float(p.heading[k]), float(p.obstacle_radius[k, m]),
                                          (float(p.footprint_length[k]), float(p.footprint_width[k])), side,
                                          tc.turning_radius_m, tc.rear_axle_behind_centre_m, self.turn_samples)

    def _turn_clearance(self, p: Sensed, o: dict[str, np.ndarray], slot: np.ndarray, avoiding: np.ndarray) -> np.ndarray:
        """:meth:`HierarchicalController._turn_clearance` (preprocessing.swept_turn_clearance_m)
        for the robots avoiding a still obstacle, 0 for the rest; the same operations in the same order."""
        rows = np.arange(len(p.heading))
        return self._swept_arrays(p, slot, avoiding, np.where(o["theta_obs"][rows, slot] >= 0.0, 1.0, -1.0))

    def _swept_arrays(self, p: Sensed, slot: np.ndarray, mask: np.ndarray, sides: np.ndarray) -> np.ndarray:
        """preprocessing.swept_turn_clearance_m for the robots in ``mask`` past obstacle ``slot``,
        toward ``sides`` (+1/-1 per robot); 0 for the rest; the same operations in the same order."""
        out = np.zeros(len(p.heading))
        k = np.flatnonzero(mask)
        if k.size == 0:
            return out
        m, tc = slot[k], self.h.spec.turn_check
        c, s_ = np.cos(p.heading[k]), np.sin(p.heading[k])
        qx, qy = -(p.centre_x[k] - p.obstacle_x[k, m]), -(p.centre_y[k] - p.obstacle_y[k, m])
        x0, y0 = qx * c + qy * s_, -qx * s_ + qy * c
        side = sides[k]
        cx, cy = -tc.rear_axle_behind_centre_m, side * tc.turning_radius_m
        ux, uy = (x0 - cx)[:, None], (y0 - cy)[:, None]
        sk = side[:, None] * self.turn_sin
        x, y = cx + ux * self.turn_cos + uy * sk, cy[:, None] - ux * sk + uy * self.turn_cos
        dx = np.abs(x) - (p.footprint_length[k] / 2.0)[:, None]
        dy = np.abs(y) - (p.footprint_width[k] / 2.0)[:, None]
        ex, ey = np.maximum(dx, 0.0), np.maximum(dy, 0.0)
        gap = np.sqrt(ex * ex + ey * ey) + np.minimum(np.maximum(dx, dy), 0.0) - p.obstacle_radius[k, m][:, None]
        out[k] = gap.min(axis=1)
        return out

    def _choose(self, o: dict[str, np.ndarray], p: Sensed) -> tuple[np.ndarray, np.ndarray]:
        """The priority obstacle (most urgent; ties: smaller breached level, then name) and
        the necessity of avoiding it."""
        n = len(p.heading)
        urgency = np.where(p.present, o["urgency"], -np.inf)
        tied = p.present & (urgency == urgency.max(axis=1, keepdims=True))
        breached = np.where(tied, o["breached"], np.inf)
        tied &= breached == breached.min(axis=1, keepdims=True)
        priority = np.where(p.present.any(axis=1), np.argmin(np.where(tied, p.name_rank, np.iinfo(np.intp).max), axis=1), -1)
        necessity = np.zeros(n)
        some = np.flatnonzero(priority >= 0)
        if some.size:
            k = priority[some]
            necessity[some] = self._run("necessity", {"breached": o["breached"][some, k], "trend": o["trend"][some, k],
                                                      "block": o["block"][some, k]}, some.size)["necessity"]
        return priority, necessity

    def _escape(self, p: Sensed, o: dict[str, np.ndarray], priority: np.ndarray, slot: np.ndarray) -> np.ndarray:
        """:meth:`HierarchicalController._escape` for N robots."""
        rows = np.arange(len(p.heading))
        if self.h.switching.escape_margin_m <= 0.0:
            return np.full(len(rows), np.inf)
        ahead = (priority >= 0) & ~o["moving"][rows, slot] & (np.abs(o["theta_obs"][rows, slot]) < 90.0)
        left = self._swept_arrays(p, slot, ahead, np.ones(len(rows)))
        right = self._swept_arrays(p, slot, ahead, -np.ones(len(rows)))
        return np.where(ahead, np.maximum(left, right), np.inf)

    def _on_course(self, carry_on: np.ndarray) -> np.ndarray:
        """:meth:`HierarchicalController._on_course` for an array of carry-on predictions."""
        margin = self.h.switching.course_margin_m
        return (carry_on < margin) & (0.0 < margin)

    def _switch(self, p: Sensed, priority: np.ndarray, necessity: np.ndarray, moving: np.ndarray,
                escape: np.ndarray, carry_on: np.ndarray) -> np.ndarray:
        """:meth:`HierarchicalController._switch` for N robots: each robot's mode this step
        (``moving``: whether its priority obstacle moves; ``escape``: :meth:`_escape`;
        ``carry_on``: its priority obstacle's carry-on prediction)."""
        sw = self.h.switching
        rows = p.rows
        mode, since = self.mode[rows], self.since[rows]
        has = priority >= 0
        threshold = np.where(mode != NAV, sw.release_threshold, sw.avoid_threshold)
        wanted = np.where(has & ((necessity >= threshold) | (escape < sw.escape_margin_m)
                                 | self._on_course(carry_on)),
                          np.where(moving, DYNAMIC, STATIC), NAV)
        fresh = np.isnan(since)
        dwelt = fresh | (p.t - np.where(fresh, p.t, since) >= sw.min_dwell_s - 1e-9)
        change = (wanted != mode) & ((wanted != NAV) | dwelt | ~has)
        self.mode[rows] = np.where(change, wanted, mode)
        self.since[rows] = np.where(change | fresh, p.t, since)
        self.sides[rows[change & (wanted == NAV)]] = 0  # back in navigation: the sides are chosen afresh
        self.pass_sides[rows[change & (wanted == NAV)]] = 0
        return self.mode[rows]

    def _run(self, role: str, values: dict[str, np.ndarray], n: int) -> dict[str, np.ndarray]:
        """One rule file for ``n`` points, with exactly the inputs and signals it declares.

        A few points go through the scalar path one by one (a batch call costs ~0.1–0.3 ms
        whatever its size; the two paths give the same bits, tests/test_fastpath.py)."""
        system = self.systems[role]
        wanted = system.input_names + system.signal_names
        if n > SCALAR_UP_TO:
            return system.evaluate({k: values[k] for k in wanted})
        columns = [values[k].tolist() for k in wanted]
        points = [system.evaluate(dict(zip(wanted, row))) for row in zip(*columns)]
        return {o: np.array([p[o] for p in points]) for o in system.output_names}


def _direction_deg(vx: np.ndarray, vy: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """:func:`preprocessing.velocity_direction_deg` over arrays."""
    return pre.wrap_deg(np.degrees(np.arctan2(vy, vx) - heading))


def _math_hypot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``math.hypot`` element by element: preprocessing uses it, and numpy's hypot rounds
    differently in about one case in a hundred (scenarios/geometry.py)."""
    return np.array(list(map(math.hypot, x.tolist(), y.tolist())), dtype=float)


def _predicted_clearance(px: np.ndarray, py: np.ndarray, vx: np.ndarray, vy: np.ndarray, heading: np.ndarray,
                         radius: np.ndarray, length: np.ndarray, width: np.ndarray, horizon_s: float) -> np.ndarray:
    """:func:`preprocessing.predicted_clearance_m` for P pairs at once: (px, py) robot minus
    obstacle, (vx, vy) the obstacle's velocity relative to the robot, all (P,)."""
    c, s_ = np.cos(heading), np.sin(heading)
    qx, qy = -px, -py
    x0, y0 = qx * c + qy * s_, -qx * s_ + qy * c
    wx, wy = vx * c + vy * s_, -vx * s_ + vy * c
    t = horizon_s * np.arange(CLEARANCE_SAMPLES) / (CLEARANCE_SAMPLES - 1)
    dx = np.abs(x0[:, None] + wx[:, None] * t) - (length / 2.0)[:, None]
    dy = np.abs(y0[:, None] + wy[:, None] * t) - (width / 2.0)[:, None]
    ex, ey = np.maximum(dx, 0.0), np.maximum(dy, 0.0)
    inside = np.minimum(np.maximum(dx, dy), 0.0)
    gap = np.hypot(ex, ey) + inside - radius[:, None]
    # The samples that may be the least, off a face (both legs non-zero: where the two
    # hypots can differ), again with math.hypot; the rest are larger whichever is used.
    i, j = np.nonzero((gap <= gap.min(axis=1, keepdims=True) + HYPOT_CANDIDATE_M) & (ex > 0.0) & (ey > 0.0))
    gap[i, j] = _math_hypot(ex[i, j], ey[i, j]) + inside[i, j] - radius[i]
    return gap.min(axis=1)



def _dodge_clear_of_equipment(way: np.ndarray, theta_boundary: np.ndarray, wall_near: np.ndarray,
                              go: np.ndarray, stand: np.ndarray, needed: float) -> np.ndarray:
    """:func:`preprocessing.dodge_clear_of_equipment_deg` element by element."""
    toward = wall_near & (np.abs(way) < 112.5) & (np.abs(pre.wrap_deg(way - theta_boundary)) < 90.0)
    kept = np.where(go >= needed, 0.0, np.where(stand > go, 180.0, way))
    return np.where(toward, kept, way)
