"""The diagnostic robot: kinematic bicycle model of Section 3.1 with actuator limits.

Conventions (docs/controller-contract.md; written down here because the paper leaves
them open):

* **Reference points.** The paper's equations ``Ẋ = v cos θ, Ẏ = v sin θ,
  θ̇ = v tan(δ)/l`` are exact for the *rear-axle centre* (the point whose velocity is
  along the heading), so the state is integrated there. The footprint (429 × 190 mm)
  is centred on the middle of the wheelbase, i.e. equal overhangs of
  (0.429 − 0.250)/2 = 89.5 mm front and back, and that footprint centre is taken as the
  **centre of mass**: the paper measures ``d_boundary`` "from the robot's centre of
  mass", and a robot of uniform build has it there. Every position a user writes or
  reads (start pose, trajectory.csv, plots, sensing origin) is this centre; the rear
  axle is an internal detail of the integrator.
* **Steering command.** The controllers' steering output is the *commanded front-wheel
  angle* δ_cmd (not a rate): the wheels turn toward it at most at the profile's
  steering rate, and |δ| ≤ atan(l / R_min) (R_min measured at the rear axle).
* **Traction.** The traction output is the commanded acceleration a, clipped to the
  profile's limits; the longitudinal response is ``v̇ = a − v / τ_drag`` with v held in
  [0, v_max] (brakes hold the robot; it never reverses).
* **Integration.** Over a control step the commands are held. Within it, δ(t) (rate
  limited ramp) and v(t) (first-order response, clamped) have exact closed forms; the
  pose (X, Y, θ) is integrated by RK4 on sub-steps no longer than ``max_substep_s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from .geometry import Rectangle


@dataclass(frozen=True)
class RobotProfile:
    """Physical parameters of one robot model (SI)."""

    name: str
    description: str
    mass_kg: float
    length_m: float
    width_m: float
    wheelbase_m: float
    min_turning_radius_m: float
    max_speed_mps: float
    max_acceleration_mps2: float
    max_braking_mps2: float
    max_steering_rate_radps: float
    drag_time_constant_s: float

    @property
    def max_steering_rad(self) -> float:
        """The largest wheel angle the robot can hold: atan(l / R_min)."""
        return math.atan(self.wheelbase_m / self.min_turning_radius_m)

    @property
    def centre_ahead_of_rear_axle_m(self) -> float:
        """Footprint centre (= centre of mass) sits at mid-wheelbase."""
        return self.wheelbase_m / 2.0


PROFILES: dict[str, RobotProfile] = {
    "robocar-1-10": RobotProfile(
        name="robocar-1-10",
        description="ZMP RoboCar 1/10 (paper Table 10); limits the paper does not give are marked",
        mass_kg=2.2,
        length_m=0.429,
        width_m=0.190,
        wheelbase_m=0.250,
        min_turning_radius_m=0.500,
        max_speed_mps=2.78,
        # Not in Table 10: generous enough never to bind on the rule levels (≈0.1 m/s²),
        # so the rule files, not the actuator, shape the motion.
        max_acceleration_mps2=1.0,
        max_braking_mps2=2.0,
        # Not in Table 10: a hobby servo sweeps 60° in ~0.15 s; 90°/s is a deliberately
        # slower, smooth steering so that step commands do not jerk the wheels.
        max_steering_rate_radps=math.radians(90.0),
        # docs/controller-contract.md: τ_drag = 1 s makes P6 = 0.1 m/s² cruise at 0.1 m/s.
        drag_time_constant_s=1.0,
    ),
}


@dataclass(frozen=True)
class RobotState:
    """State [X, Y, θ, v, δ] with (X, Y) the **rear-axle** centre (see module doc)."""

    x: float
    y: float
    heading: float
    speed: float
    steering: float


@dataclass(frozen=True)
class Command:
    """What a controller asks for: commanded acceleration and front-wheel angle."""

    acceleration: float
    steering: float


class Robot:
    """One robot of a profile, stepping its state under held commands."""

    def __init__(self, profile: RobotProfile, state: RobotState, *, max_substep_s: float = 0.01):
        self.profile = profile
        self.state = state
        self.max_substep_s = max_substep_s

    @classmethod
    def at_centre(cls, profile: RobotProfile, cx: float, cy: float, heading: float) -> "Robot":
        """A robot at rest whose footprint centre is at (cx, cy)."""
        off = profile.centre_ahead_of_rear_axle_m
        rear = RobotState(cx - off * math.cos(heading), cy - off * math.sin(heading), heading, 0.0, 0.0)
        return cls(profile, rear)

    # -- where the body is -------------------------------------------------------
    def centre(self) -> tuple[float, float]:
        return centre_of(self.profile, self.state)

    def footprint(self) -> Rectangle:
        return footprint_of(self.profile, self.state)

    def front_centre(self) -> tuple[float, float]:
        return self.footprint().front_centre()

    def velocity(self) -> tuple[float, float]:
        """World velocity of the robot as the paper uses it: speed along the heading."""
        v, th = self.state.speed, self.state.heading
        return v * math.cos(th), v * math.sin(th)

    # -- motion ------------------------------------------------------------------
    def limit(self, command: Command) -> Command:
        """The command the actuators can follow: acceleration and wheel-angle limits."""
        p = self.profile
        a = min(p.max_acceleration_mps2, max(-p.max_braking_mps2, command.acceleration))
        d = min(p.max_steering_rad, max(-p.max_steering_rad, command.steering))
        return Command(a, d)

    def step(self, command: Command, dt: float) -> RobotState:
        """Advance by ``dt`` seconds holding ``command``; returns (and keeps) the new state."""
        cmd = self.limit(command)
        n = max(1, math.ceil(dt / self.max_substep_s - 1e-9))
        h = dt / n
        s = self.state
        for _ in range(n):
            s = _substep(self.profile, s, cmd, h)
        self.state = s
        return s


def centre_of(profile: RobotProfile, state: RobotState) -> tuple[float, float]:
    off = profile.centre_ahead_of_rear_axle_m
    return state.x + off * math.cos(state.heading), state.y + off * math.sin(state.heading)


def footprint_of(profile: RobotProfile, state: RobotState) -> Rectangle:
    cx, cy = centre_of(profile, state)
    return Rectangle(cx, cy, state.heading, profile.length_m, profile.width_m)


def speed_after(v0: float, a: float, tau: float, v_max: float, t: float) -> float:
    """Exact solution of v̇ = a − v/τ from v0 after t, held in [0, v_max].

    The unclamped solution moves monotonically toward a·τ, so once it leaves
    [0, v_max] it never comes back within the step: clamping it is exact.
    """
    v = a * tau + (v0 - a * tau) * math.exp(-t / tau)
    return min(v_max, max(0.0, v))


def steering_after(d0: float, d_cmd: float, rate: float, t: float) -> float:
    """Wheel angle after t when it turns toward d_cmd at most at ``rate``."""
    gap = d_cmd - d0
    reach = rate * t
    return d_cmd if abs(gap) <= reach else d0 + math.copysign(reach, gap)


def _substep(p: RobotProfile, s: RobotState, cmd: Command, h: float) -> RobotState:
    tau, vmax, rate = p.drag_time_constant_s, p.max_speed_mps, p.max_steering_rate_radps

    def derivatives(t: float, heading: float) -> tuple[float, float, float]:
        v = speed_after(s.speed, cmd.acceleration, tau, vmax, t)
        d = steering_after(s.steering, cmd.steering, rate, t)
        return v * math.cos(heading), v * math.sin(heading), v * math.tan(d) / p.wheelbase_m

    k1 = derivatives(0.0, s.heading)
    k2 = derivatives(h / 2, s.heading + h / 2 * k1[2])
    k3 = derivatives(h / 2, s.heading + h / 2 * k2[2])
    k4 = derivatives(h, s.heading + h * k3[2])
    dx, dy, dth = ((a + 2 * b + 2 * c + d) / 6.0 for a, b, c, d in zip(k1, k2, k3, k4))
    return replace(
        s,
        x=s.x + h * dx,
        y=s.y + h * dy,
        heading=_wrap_pi(s.heading + h * dth),
        speed=speed_after(s.speed, cmd.acceleration, tau, vmax, h),
        steering=steering_after(s.steering, cmd.steering, rate, h),
    )


def _wrap_pi(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def get_profile(name: str) -> RobotProfile:
    """The built-in profile ``name``; KeyError names the known ones."""
    try:
        return PROFILES[name]
    except KeyError:
        raise KeyError(f"unknown robot profile '{name}'; known: {', '.join(sorted(PROFILES))}") from None
