"""The hierarchical fuzzy controller of Sections 2 and 5.

Each control step:

1. θ_fault from the 16 normalised intensities (``fault_azimuth``).
2. For every obstacle: breached level, trend and block angles → urgency (``urgency``).
   The most urgent obstacle is the *priority obstacle* (ties: the smaller breached
   level, then the name, so the choice is reproducible).
3. Necessity for the priority obstacle (``necessity``). At or above T_avoid the robot
   avoids it, with ``dynamic_avoidance`` when the obstacle moves (its speed at least
   ``moving_speed_threshold_mps``) and ``static_avoidance`` otherwise; so too, for a still
   obstacle ahead, once the better of the two full-lock turns past it would leave less
   than ``switching.escape_margin_m`` (issue 10; ``turn_check``,
   ``preprocessing.swept_turn_clearance_m``), and for a moving one once carrying straight
   on (at v_max or at its current velocity) would pass it within
   ``switching.course_margin_m`` (its ``carry_on`` prediction);
   otherwise, or with no obstacle at all, it
   navigates (``navigation``, which also reads the previous step's steering command,
   ``steering_prev``).
4. Whatever controller ran, its command passes ``equipment_protection`` last (issue 10):
   on/inside the protection boundary with the equipment ahead the traction is capped
   at a brake, so no rule of any other file can drive the robot into the equipment.

Conventions (all from docs/controller-contract.md, computed in preprocessing.py):

* An obstacle is "moving" by its sensed speed *now*: one that has stopped is static,
  with the static safety radius and the static trend.
* ``d_obs`` is the footprint-to-surface clearance or the centre distance, as the
  hierarchy's ``safety_boundary.distance`` says.
* Every angle handed to a rule file is in degrees, robot frame; conversion happens in
  :meth:`HierarchicalController.obstacle_inputs` and :meth:`navigation_inputs` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from . import preprocessing as pre
from .hierarchy import Hierarchy
from .robot import Command
from .sensing import MICROPHONES, ObstacleView, Perception

NAVIGATION = "navigation"
AVOID_STATIC = "avoid_static"
AVOID_DYNAMIC = "avoid_dynamic"


@dataclass(frozen=True)
class ObstacleAssessment:
    """The crisp preprocessing of one obstacle and its urgency."""

    name: str
    moving: bool
    distance: float
    safety_radius: float
    breached: float
    theta_obs: float      # deg
    theta_obs_v: float    # deg (direction of its own velocity; 0 when still)
    trend: float          # deg
    block: float          # deg
    urgency: float
    dodge: float = 0.0    # deg, the way out of a moving obstacle's path (preprocessing.dodge_direction_deg)
    carry_on: float = math.inf  # m, the least gap carrying straight on, at v_max or as now (inf: still, or drawing away)
    give_way: bool = False  # closing on the robot, carrying on would meet it and standing still lets it by


@dataclass(frozen=True)
class Decision:
    """What the controller decided and why, for logging."""

    mode: str
    theta_fault: float         # deg
    theta_boundary: float      # deg
    d_boundary: float          # m
    delta_theta: float         # deg
    priority: str | None
    necessity: float
    assessments: tuple[ObstacleAssessment, ...] = field(default_factory=tuple)
    steering_deg: float = 0.0           # the command after equipment protection
    traction: float = 0.0
    mode_traction: float = 0.0          # what the mode's controller asked for, before protection

    @property
    def urgencies(self) -> dict[str, float]:
        return {a.name: a.urgency for a in self.assessments}


class HierarchicalController:
    def __init__(self, hierarchy: Hierarchy):
        self.h = hierarchy
        self.systems = hierarchy.systems
        s = hierarchy.safety
        self.r_safe_static = pre.static_safety_radius_m(s.v_max_mps, s.a_max_mps2, s.t_delay_s, s.sensor_error_m)
        self._mode = NAVIGATION          # the switching state: current mode and since when (s)
        self._since: float | None = None
        # The side of each moving obstacle's relative path the robot has chosen to pass on
        # (+1: the path on the robot's right): kept while avoiding, so that a tie, decided
        # once, is not decided again every step (preprocessing.dodge_direction_deg).
        self._dodge_sides: dict[str, int] = {}
        # The side of each still obstacle the robot has chosen to pass it on (+1: its left),
        # kept while avoiding for the same reason (preprocessing.static_pass_side).
        self._pass_sides: dict[str, int] = {}
        self._steering_prev = 0.0        # the last command's steering (deg): navigation's steering_prev
        tc = hierarchy.spec.turn_check
        self._turn_samples = pre.turn_samples(tc.max_turn_deg, tc.step_deg)

    # -- the pieces ----------------------------------------------------------------
    def fault_azimuth_deg(self, p: Perception) -> float:
        values = {"I_" + m: p.intensities[m] for m in MICROPHONES}
        return self._run("fault_azimuth", values)["theta_fault"]

    def navigation_inputs(self, p: Perception, theta_fault: float) -> dict[str, float]:
        walls = [(w.distance, math.degrees(w.bearing)) for w in p.equipment.walls] or \
            [(p.equipment.distance, math.degrees(p.equipment.bearing))]
        theta_boundary = pre.equipment_bearing_deg(walls, self.h.spec.equipment.bearing_blend_m)
        return {
            "theta_fault": theta_fault,
            "theta_boundary": theta_boundary,
            "delta_theta": pre.delta_theta_deg(theta_fault, theta_boundary),
            "d_boundary": p.equipment.boundary_distance,
            "steering_prev": self._steering_prev,
        }

    def obstacle_inputs(self, p: Perception, o: ObstacleView, nav: dict[str, float]) -> ObstacleAssessment:
        s, sw, mo = self.h.safety, self.h.switching, self.h.spec.moving_obstacles
        theta_fault = nav["theta_fault"]
        moving = o.speed >= sw.moving_speed_threshold_mps
        distance = o.clearance if s.distance == "clearance" else o.centre_distance
        theta_obs = math.degrees(o.bearing)
        block = pre.block_angle_deg(theta_fault, theta_obs)
        dodge, carry_on, give_way = 0.0, math.inf, False
        if moving:
            v_rel = pre.relative_speed_mps(o.velocity, p.velocity)
            radius = pre.dynamic_safety_radius_m(self.r_safe_static, s.k_s, v_rel, s.a_max_mps2)
            intended = (s.v_max_mps * math.cos(p.heading), s.v_max_mps * math.sin(p.heading))
            own = intended if mo.relative_to == "intended_motion" else p.velocity
            rel_velocity = (o.velocity[0] - own[0], o.velocity[1] - own[1])
            trend = pre.dynamic_trend_deg(pre.velocity_direction_deg(rel_velocity, p.heading), theta_obs)
            theta_obs_v = pre.velocity_direction_deg(o.velocity, p.heading)
            if mo.block == "collision_course":
                block = pre.collision_course_deg(trend)
            apart = (p.centre[0] - o.position[0], p.centre[1] - o.position[1])
            go = (o.velocity[0] - intended[0], o.velocity[1] - intended[1])
            clearances = [pre.predicted_clearance_m(apart, v, p.heading, o.radius, p.footprint, mo.dodge_horizon_s)
                          for v in (go, o.velocity)]
            dodge, side = pre.dodge_direction_deg(
                apart, o.velocity, intended, p.heading,
                clearance_go_m=clearances[0], clearance_stop_m=clearances[1], needed_m=mo.dodge_clearance_m,
                tie_m=mo.dodge_tie_m, theta_fault_deg=theta_fault, theta_boundary_deg=nav["theta_boundary"],
                wall_near=nav["d_boundary"] < mo.dodge_wall_near_m, committed=self._dodge_sides.get(o.name))
            self._dodge_sides[o.name] = side
            carry_on = self._carry_on(p, o, apart, go, clearances[0])
            give_way = self._give_way(apart, o.velocity, carry_on, clearances[1])
            dodge = pre.dodge_clear_of_equipment_deg(
                dodge, nav["theta_boundary"], nav["d_boundary"] < mo.dodge_wall_near_m,
                clearance_go_m=clearances[0], clearance_stop_m=clearances[1], needed_m=mo.dodge_clearance_m)
        else:
            radius = self.r_safe_static
            trend = pre.static_trend_deg(theta_obs)
            theta_obs_v = 0.0
        breached = pre.breached_level(distance, radius)
        urgency = self._run("urgency", {"breached": breached, "trend": trend, "block": block})["urgency"]
        return ObstacleAssessment(o.name, moving, distance, radius, breached, theta_obs, theta_obs_v,
                                  trend, block, urgency, dodge, carry_on, give_way)

    def _carry_on(self, p: Perception, o: ObstacleView, apart: tuple[float, float], go: tuple[float, float],
                  clearance_go: float) -> float:
        """ObstacleAssessment.carry_on: the lesser of the least gaps carrying straight on at v_max
        (``clearance_go``, the dodge's) and at the robot's current velocity (slower near walls and
        in turns, where the v_max prediction outruns an obstacle that catches the robot up). Each
        counts only while the obstacle closes (its centre distance shrinking): one near now but
        drawing away is no reason to avoid it."""
        now = (o.velocity[0] - p.velocity[0], o.velocity[1] - p.velocity[1])
        at_v_max = clearance_go if apart[0] * go[0] + apart[1] * go[1] > 0.0 else math.inf
        if apart[0] * now[0] + apart[1] * now[1] <= 0.0:
            return at_v_max
        at_now = pre.predicted_clearance_m(apart, now, p.heading, o.radius, p.footprint,
                                           self.h.spec.moving_obstacles.dodge_horizon_s)
        return min(at_v_max, at_now)

    def _give_way(self, apart: tuple[float, float], velocity: tuple[float, float], carry_on: float,
                  clearance_stop: float) -> bool:
        """ObstacleAssessment.give_way (static_avoidance's give_way): carrying on would pass the
        obstacle within switching.course_margin_m, standing still would keep
        moving_obstacles.dodge_clearance_m, and the obstacle closes on a robot that stands, its
        closest approach within the dodge horizon (a standing prediction cut off by the horizon
        before the obstacle comes by says nothing of standing)."""
        mo = self.h.spec.moving_obstacles
        closing = apart[0] * velocity[0] + apart[1] * velocity[1]
        return (self._on_course(carry_on) and clearance_stop >= mo.dodge_clearance_m
                and 0.0 < closing < mo.dodge_horizon_s * (velocity[0] * velocity[0] + velocity[1] * velocity[1]))

    def _on_course(self, carry_on: float) -> bool:
        """Carrying on would pass within switching.course_margin_m (never with the margin 0: off)."""
        margin = self.h.switching.course_margin_m
        return 0.0 < margin and carry_on < margin

    @staticmethod
    def priority_of(assessments: list[ObstacleAssessment]) -> ObstacleAssessment | None:
        if not assessments:
            return None
        return min(assessments, key=lambda a: (-a.urgency, a.breached, a.name))

    # -- one step --------------------------------------------------------------------
    def decide(self, p: Perception) -> tuple[Command, Decision]:
        theta_fault = self.fault_azimuth_deg(p)
        nav = self.navigation_inputs(p, theta_fault)
        assessments = [self.obstacle_inputs(p, o, nav) for o in p.obstacles]
        priority = self.priority_of(assessments)
        necessity = 0.0
        if priority is not None:
            necessity = self._run("necessity", {"breached": priority.breached, "trend": priority.trend,
                                                "block": priority.block})["necessity"]
        escape = self._escape(p, priority)
        mode = self._switch(p.t, necessity, priority, escape)
        giving_way = float(any(a.give_way for a in assessments))  # navigation's and static avoidance's give_way
        if mode == NAVIGATION:
            out = self._run("navigation", dict(nav, give_way=giving_way))
        else:
            values = dict(nav, breached=priority.breached, theta_obs=priority.theta_obs,
                          theta_obs_v=priority.theta_obs_v, theta_dodge=priority.dodge,
                          pass_side=self._pass_side(p, priority, nav) if mode == AVOID_STATIC else 0.0,
                          turn_clearance=self._turn_clearance(p, priority) if mode == AVOID_STATIC else 0.0,
                          give_way=giving_way if mode == AVOID_STATIC else 0.0)
            out = self._run("dynamic_avoidance" if mode == AVOID_DYNAMIC else "static_avoidance", values)
        guarded = self._run("equipment_protection", dict(nav, steering_in=out["steering"], traction_in=out["traction"],
                                                         theta_obs=180.0 if mode == NAVIGATION else priority.theta_obs))
        steering, traction = guarded["steering"], guarded["traction"]
        self._steering_prev = steering
        decision = Decision(
            mode=mode,
            theta_fault=theta_fault,
            theta_boundary=nav["theta_boundary"],
            d_boundary=nav["d_boundary"],
            delta_theta=nav["delta_theta"],
            priority=priority.name if priority else None,
            necessity=necessity,
            assessments=tuple(assessments),
            steering_deg=steering,
            traction=traction,
            mode_traction=out["traction"],
        )
        return Command(acceleration=traction, steering=math.radians(steering)), decision

    def _turn_clearance(self, p: Perception, priority: ObstacleAssessment) -> float:
        """static_avoidance's turn_clearance: what a full-lock turn toward the avoided obstacle's side leaves."""
        o = next(o for o in p.obstacles if o.name == priority.name)
        return self._swept(p, o, 1 if priority.theta_obs >= 0.0 else -1)

    def _swept(self, p: Perception, o: ObstacleView, side: int) -> float:
        """preprocessing.swept_turn_clearance_m for obstacle ``o``, a full-lock turn toward ``side``."""
        tc = self.h.spec.turn_check
        apart = (p.centre[0] - o.position[0], p.centre[1] - o.position[1])
        return pre.swept_turn_clearance_m(apart, p.heading, o.radius, p.footprint, side,
                                          tc.turning_radius_m, tc.rear_axle_behind_centre_m, self._turn_samples)

    def _pass_side(self, p: Perception, priority: ObstacleAssessment, nav: dict[str, float]) -> float:
        """static_avoidance's pass_side for the avoided still obstacle: chosen once, then kept."""
        side = self._pass_sides.get(priority.name)
        if side is None:
            o = next(o for o in p.obstacles if o.name == priority.name)
            walls = [(w.distance, math.degrees(w.bearing)) for w in p.equipment.walls]
            side = pre.static_pass_side(priority.theta_obs, nav["theta_fault"], o.centre_distance, o.radius, walls,
                                        half_width_m=p.footprint[1] / 2.0, half_length_m=p.footprint[0] / 2.0,
                                        protection_margin_m=self.h.spec.equipment.protection_margin_m,
                                        turn_clearance_m=(self._swept(p, o, 1), self._swept(p, o, -1)))
            self._pass_sides[priority.name] = side
        return float(side)

    def _escape(self, p: Perception, priority: ObstacleAssessment | None) -> float:
        """The room the better of the two full-lock turns leaves past the priority obstacle (m):
        switching.escape_margin_m. inf when there is none, when it moves (the swept check
        holds it still), when it is abeam or behind (no turn is needed to pass it) and when the
        margin is 0 (the trigger off: not even an overlap counts)."""
        if self.h.switching.escape_margin_m <= 0.0 or priority is None or priority.moving \
                or abs(priority.theta_obs) >= 90.0:
            return math.inf
        o = next(o for o in p.obstacles if o.name == priority.name)
        return max(self._swept(p, o, 1), self._swept(p, o, -1))

    def _switch(self, t: float, necessity: float, priority: ObstacleAssessment | None, escape: float) -> str:
        """The mode for this step: T_avoid to enter avoidance, release_threshold to leave it, an
        escape (the better full-lock turn past a still obstacle ahead) below escape_margin_m
        or a moving obstacle's carry-on prediction below course_margin_m enters or holds it
        too, and no change before min_dwell_s in the current mode (switching block of the
        hierarchy)."""
        sw = self.h.switching
        avoiding = self._mode != NAVIGATION
        wanted_avoid = priority is not None and (necessity >= (sw.release_threshold if avoiding else sw.avoid_threshold)
                                                 or escape < sw.escape_margin_m
                                                 or self._on_course(priority.carry_on))
        wanted = (AVOID_DYNAMIC if priority.moving else AVOID_STATIC) if wanted_avoid else NAVIGATION
        dwelt = self._since is None or t - self._since >= sw.min_dwell_s - 1e-9
        # Avoidance starts at once (safety first); going back to navigation waits out the dwell,
        # unless there is nothing left to avoid.
        if wanted != self._mode and (wanted != NAVIGATION or dwelt or priority is None):
            self._mode, self._since = wanted, t
            if wanted == NAVIGATION:
                self._dodge_sides.clear()
                self._pass_sides.clear()
        elif self._since is None:
            self._since = t
        return self._mode

    def _run(self, role: str, values: dict[str, float]) -> dict[str, float]:
        """Evaluate one rule file with exactly the inputs and signals it declares."""
        system = self.systems[role]
        wanted = system.input_names + system.signal_names
        return system.evaluate({k: values[k] for k in wanted})
