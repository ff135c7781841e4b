"""The crisp formulas that turn sensed quantities into rule-file inputs.

One small function per formula of the paper / docs/controller-contract.md. Angles
here are **degrees** in the robot frame (0 = straight ahead, + = left), as the rule
files expect; SI everywhere else. The controller converts radians to degrees once,
before calling these.
"""

from __future__ import annotations

import math

from .geometry import atan2, norm


def wrap_deg(angle_deg: float) -> float:
    """wrap(θ) = ((θ + 180) mod 360) − 180, into [−180, 180)."""
    return (angle_deg + 180.0) % 360.0 - 180.0


def robot_frame_bearing_deg(world_direction_rad: float, heading_rad: float) -> float:
    """A world direction seen from the robot: wrap(φ − φ_robot), in degrees."""
    return wrap_deg(math.degrees(world_direction_rad - heading_rad))


def bearing_to_deg(from_xy: tuple[float, float], heading_rad: float, to_xy: tuple[float, float]) -> float:
    """θ_obs: bearing of ``to_xy`` from ``from_xy`` in the robot frame (paper Sec. 4.1.1)."""
    direction = atan2(to_xy[1] - from_xy[1], to_xy[0] - from_xy[0])
    return robot_frame_bearing_deg(direction, heading_rad)


def velocity_direction_deg(velocity_xy: tuple[float, float], heading_rad: float) -> float:
    """θ_obs_v: direction of a world velocity in the robot frame (paper Sec. 4.2.1).

    A zero vector has no direction; atan2(0, 0) = 0 ("forward") is returned, which is
    harmless because callers only use it for obstacles classed as moving.
    """
    return robot_frame_bearing_deg(atan2(velocity_xy[1], velocity_xy[0]), heading_rad)


def delta_theta_deg(theta_fault_deg: float, theta_boundary_deg: float) -> float:
    """Δθ_fault-boundary = |wrap(θ_fault − θ_boundary)|, in [0, 180]."""
    return abs(wrap_deg(theta_fault_deg - theta_boundary_deg))


def stopping_distance_m(v_max: float, a_max: float) -> float:
    """d_stop = v_max² / (2 a_max)."""
    return v_max * v_max / (2.0 * a_max)


def delay_distance_m(v_max: float, t_delay: float) -> float:
    """d_delay = v_max · t_delay."""
    return v_max * t_delay


def static_safety_radius_m(v_max: float, a_max: float, t_delay: float, sensor_error: float) -> float:
    """R_safe_sta = d_stop + d_delay + ε_sensor."""
    return stopping_distance_m(v_max, a_max) + delay_distance_m(v_max, t_delay) + sensor_error


def relative_speed_mps(v_obs: tuple[float, float], v_robot: tuple[float, float]) -> float:
    """v_rel = |v_obs − v_robot| (vectors, world frame)."""
    return norm(v_obs[0] - v_robot[0], v_obs[1] - v_robot[1])


def dynamic_safety_radius_m(r_safe_static: float, k_s: float, v_rel: float, a_max: float) -> float:
    """R_safe_dyn = R_safe_sta + k · v_rel² / (2 a_max)."""
    return r_safe_static + k_s * v_rel * v_rel / (2.0 * a_max)


def breached_level(distance_m: float, safety_radius_m: float) -> float:
    """L = d_obs / R_safe (≥ 0; < 1 means inside the safety boundary)."""
    return max(0.0, distance_m) / safety_radius_m


def block_angle_deg(theta_fault_deg: float, theta_obs_deg: float) -> float:
    """θ_block = wrap(θ_fault − θ_obs): 0 when the obstacle sits on the way to the fault."""
    return wrap_deg(theta_fault_deg - theta_obs_deg)


def dynamic_trend_deg(theta_rel_v_deg: float, theta_obs_deg: float) -> float:
    """θ_dyn_trend = wrap(θ_rel_v − θ_obs); ±180 = moving straight at the robot (Approach)."""
    return wrap_deg(theta_rel_v_deg - theta_obs_deg)


def static_trend_deg(theta_obs_deg: float) -> float:
    """θ_sta_trend = wrap(180 − θ_obs): a still obstacle drifts backwards past a forward-moving robot."""
    return wrap_deg(180.0 - theta_obs_deg)


def equipment_bearing_deg(walls: list[tuple[float, float]], blend_m: float) -> float:
    """θ_boundary: bearing of the nearest equipment, blended across a corner (degrees).

    ``walls`` are (distance m, bearing deg) of each equipment wall's nearest point. The
    paper's θ_boundary is the bearing of the single nearest point; in a corner that jumps
    by 90° where the two walls are equally near (the bisector), and a controller steering
    away from "the" wall turns toward the other one. Here each wall's unit vector is
    weighted by exp(−(d − d_min) / blend_m) and θ_boundary is the direction of the sum: on
    the bisector it points into the corner, a wall farther than a few blend_m no longer
    counts, and blend_m = 0 is the paper's definition.
    """
    nearest = min(d for d, _ in walls)
    if blend_m <= 0.0:
        return next(b for d, b in walls if d == nearest)
    sx = sy = 0.0
    for d, b in walls:
        w = math.exp(-(d - nearest) / blend_m)
        sx += w * math.cos(math.radians(b))
        sy += w * math.sin(math.radians(b))
    return math.degrees(math.atan2(sy, sx))


def collision_course_deg(trend_deg: float) -> float:
    """θ_block of a MOVING obstacle: how far its relative motion points off the robot.

    wrap(θ_trend + 180): 0 when it moves (relative to the robot) straight at the robot,
    ±90 when it moves across the line of sight, ±180 when straight away. The paper's
    θ_block = wrap(θ_fault − θ_obs) asks whether an obstacle lies on the way to the fault;
    for a moving obstacle what matters is whether it is on a collision course: one
    crossing the robot's path from the side was NoBlock and never avoided (issue 10,
    failure 5). Its miss distance is d · sin|θ|. Chosen by the hierarchy's
    ``moving_obstacles.block``.
    """
    return wrap_deg(trend_deg + 180.0)


def predicted_clearance_m(
    robot_minus_obstacle: tuple[float, float],
    velocity_rel: tuple[float, float],
    heading_rad: float,
    radius_m: float,
    footprint: tuple[float, float],
    horizon_s: float,
    samples: int = 41,
) -> float:
    """Least gap between the robot's footprint and an obstacle over the next ``horizon_s``.

    The obstacle moves at ``velocity_rel`` relative to the robot (the robot holding its
    heading), a straight line in the robot's frame; the footprint (length, width) is
    centred on the robot's centre of mass. Sampled at ``samples`` instants (the gap along
    a line is unimodal within each face's zone, and the samples are 0.25 s apart over the
    default 10 s).
    """
    c, s_ = math.cos(heading_rad), math.sin(heading_rad)
    qx, qy = -robot_minus_obstacle[0], -robot_minus_obstacle[1]
    x0, y0 = qx * c + qy * s_, -qx * s_ + qy * c                   # obstacle in the robot frame
    vx, vy = velocity_rel[0] * c + velocity_rel[1] * s_, -velocity_rel[0] * s_ + velocity_rel[1] * c
    hl, hw = footprint[0] / 2.0, footprint[1] / 2.0
    best = math.inf
    for k in range(samples):
        t = horizon_s * k / (samples - 1)
        dx, dy = abs(x0 + vx * t) - hl, abs(y0 + vy * t) - hw
        gap = math.hypot(max(dx, 0.0), max(dy, 0.0)) + min(max(dx, dy), 0.0) - radius_m
        best = min(best, gap)
    return best


# The heading changes at which swept_turn_clearance_m looks at the footprint: cos and sin
# computed once, here, so that every controller (one robot, arrays, generated C) rotates by
# the very same numbers (cos/sin of the sample angles: no libm call per sample to agree on).
def turn_samples(max_turn_deg: float, step_deg: float) -> tuple[tuple[float, float], ...]:
    """(cos φ, sin φ) for φ = 0, step, 2·step, … up to max_turn_deg (inclusive when it falls on a step)."""
    count = int(math.floor(max_turn_deg / step_deg + 1e-9)) + 1
    return tuple((math.cos(math.radians(k * step_deg)), math.sin(math.radians(k * step_deg))) for k in range(count))


def swept_turn_clearance_m(
    robot_minus_obstacle: tuple[float, float],
    heading_rad: float,
    radius_m: float,
    footprint: tuple[float, float],
    side: int,
    turning_radius_m: float,
    rear_axle_behind_centre_m: float,
    samples: tuple[tuple[float, float], ...],
) -> float:
    """Least gap between a still obstacle and the footprint as the robot turns at full lock.

    The robot drives forward at full lock toward ``side`` (+1 left, −1 right): its footprint
    (length, width; centred on the robot's centre) rotates about the turning centre, on
    that side of the rear axle at ``turning_radius_m``. The footprint is looked at after
    each heading change in ``samples`` (:func:`turn_samples`); equivalently the obstacle is
    rotated the other way about the turning centre, in the robot's frame. Whether a turn
    toward the side an obstacle is on clears it is a matter of where it sits relative to
    that centre (an obstacle abeam and close lies inside the inner circle the robot sweeps
    round; one farther out meets the robot's side), which no rule on bearing and distance
    alone can say.
    """
    c, s_ = math.cos(heading_rad), math.sin(heading_rad)
    qx, qy = -robot_minus_obstacle[0], -robot_minus_obstacle[1]
    x0, y0 = qx * c + qy * s_, -qx * s_ + qy * c                   # obstacle in the robot frame
    cx, cy = -rear_axle_behind_centre_m, side * turning_radius_m     # turning centre, robot frame
    ux, uy = x0 - cx, y0 - cy
    hl, hw = footprint[0] / 2.0, footprint[1] / 2.0
    best = math.inf
    for cos_k, sin_k in samples:
        sk = side * sin_k
        x, y = cx + ux * cos_k + uy * sk, cy - ux * sk + uy * cos_k
        dx, dy = abs(x) - hl, abs(y) - hw
        ex, ey = max(dx, 0.0), max(dy, 0.0)
        gap = math.sqrt(ex * ex + ey * ey) + min(max(dx, dy), 0.0) - radius_m
        best = min(best, gap)
    return best


def dodge_direction_deg(
    robot_minus_obstacle: tuple[float, float],
    obstacle_velocity: tuple[float, float],
    intended_velocity: tuple[float, float],
    heading_rad: float,
    *,
    clearance_go_m: float,
    clearance_stop_m: float,
    needed_m: float,
    tie_m: float,
    theta_fault_deg: float,
    theta_boundary_deg: float,
    wall_near: bool,
    committed: int | None = None,
) -> tuple[float, int]:
    """θ_dodge: which way the robot should move to pass a moving obstacle (deg, robot frame),
    and the side chosen (+1: the relative velocity turned +90°, -1: turned -90°; the
    controller keeps it to settle later ties the same way).

    Two ways to let a moving obstacle by: carry on (the robot at its intended velocity) or
    stop; ``clearance_go_m`` and ``clearance_stop_m`` are the least footprint gaps each
    would leave (predicted_clearance_m). The robot carries on if that keeps ``needed_m``;
    else it stops if that does, or if standing still would at least not be touched and
    leaves more than carrying on; otherwise it carries on and moves out of the way
    (standing in an obstacle's path waiting to be hit is never the answer). θ_dodge is the
    direction, perpendicular to the chosen relative path and toward the robot's side of
    it, in which the robot's own motion increases the miss distance fastest: ahead means
    keep going, behind means brake (let it pass), beside means turn that way. When the
    robot is within ``tie_m`` of the path (either side is as short) the side is the
    ``committed`` one if any, else chosen: away from near equipment; else the side with
    forward motion; else the fault's side; else left (the paper's tie-break, Section 6.3).
    """
    stop = clearance_go_m < needed_m and (clearance_stop_m >= needed_m or clearance_stop_m > max(clearance_go_m, 0.0))
    if stop:
        ux, uy = obstacle_velocity
    else:
        ux, uy = obstacle_velocity[0] - intended_velocity[0], obstacle_velocity[1] - intended_velocity[1]
    px, py = robot_minus_obstacle
    speed = math.hypot(ux, uy)
    if speed < 1e-9:
        return wrap_deg(math.degrees(math.atan2(py, px) - heading_rad)), committed or 1
    miss = (ux * py - uy * px) / speed            # signed distance of the robot from the relative path
    left_normal = wrap_deg(math.degrees(math.atan2(ux, -uy) - heading_rad))   # u turned +90 deg
    by_side = {1: left_normal, -1: wrap_deg(left_normal + 180.0)}
    if abs(miss) > tie_m:
        side = 1 if miss > 0 else -1
    elif committed in by_side:
        side = committed
    else:
        side = max(by_side, key=lambda k: _dodge_preference(by_side[k], theta_fault_deg, theta_boundary_deg, wall_near))
    return by_side[side], side


def _dodge_preference(direction_deg: float, theta_fault_deg: float, theta_boundary_deg: float,
                      wall_near: bool) -> tuple[float, ...]:
    """Sort key for the two ways out of an obstacle's path (larger is better)."""
    away_from_wall = abs(wrap_deg(direction_deg - theta_boundary_deg)) if wall_near else 0.0
    forward = math.cos(math.radians(direction_deg))
    toward_fault = math.copysign(1.0, direction_deg) * math.copysign(1.0, theta_fault_deg) if abs(theta_fault_deg) > 1.0 else 0.0
    left = 1.0 if direction_deg >= 0.0 else 0.0
    return (round(away_from_wall / 45.0), round(forward, 6) > 0.05, toward_fault, left)


# -- static avoidance: which side of a still obstacle to pass ------------------------------
PASS_CLEARANCE_M = 0.05      # the clean-success clearance to obstacle and equipment
PASS_FAULT_CLEAR_DEG = 10.0  # the fault line must miss the obstacle by this much more than its half-width
PASS_TIE_DEG = 5.0           # an obstacle within this of dead ahead has no "natural" side
PASS_TURN_PREFER_M = 0.01    # a full-lock turn that leaves 1 cm more room decides a tie (static_pass_side, 4.)
PASS_TURN_RADIUS_M = 0.6     # the centre of mass's turn at the avoidance's L3 (0.25 m / tan 24 deg = 0.56 m) and the steering's lag
# The room a gap beside a still obstacle must leave the robot to steer through it (issue 10,
# eighth round): the gap test (static_pass_side, 2.) compared the gap with the exact width of a
# robot passing parallel to the wall (margin + w/2 + 5 cm), with no slack. A robot passes a
# gap at an angle, turning round the obstacle: the footprint's half-extent across the gap,
# (w cos a + l sin a) / 2, is 9.4 cm more than w/2 at a = 30 deg (0.429 x 0.190 m). Robots
# steered into gaps 0-10 cm wider than that bound and stalled at the boundary or grazed the
# obstacle. Tuning seeds 1600-1800 (600 worlds per family) at 0 / 0.05 / 0.10 / 0.15 / 0.20 m:
# static 575 / 576 / 577 / 577 / 577, moving 578 / 579 / 579 / 579 / 579, mixed 559 / 560 /
# 560 / 560 / 560 clean, contacts unchanged; validation seed 2100 (400 mixed worlds) 365 at
# 0 and 0.10, 363 at 0.15; seed 2000 (200 per family) mixed 176 -> 177 at 0.10.
PASS_GAP_SLACK_M = 0.10


def static_pass_side(theta_obs_deg: float, theta_fault_deg: float, centre_distance_m: float, radius_m: float,
                     walls: list[tuple[float, float]], *, half_width_m: float, half_length_m: float,
                     protection_margin_m: float, turn_clearance_m: tuple[float, float] | None = None) -> int:
    """Which side of a still obstacle to pass it on: +1 its left (turn left), −1 its right.

    Issue 10 (failure mode 4 and static-3), our design; the paper's Table 3 Z column uses
    sgn(θ_fault) far from equipment and −sgn(θ_boundary) near it, two opposite-signed rows
    that a T–S weighted mean averages to no steering at all between them. One side, in
    this order:

    1. The fault's side when the fault's direction lies beyond the obstacle on that side,
       clear of it by its angular half-width asin((r + w/2 + 5 cm) / D) plus
       ``PASS_FAULT_CLEAR_DEG``: the robot is then not passing the obstacle but heading
       beside it to the fault, whatever lies beyond (static-3: the pillar touching the wall
       past the fault). On the natural side (away from the obstacle's bearing) always; across
       the obstacle's front only if the turn clears it (as in 2.): with the robot arriving
       straighter (navigation's Arrival table) static-3's pillar lay 15° left of the heading
       with the fault 51° left, and "the natural side" sent the robot right round the pillar,
       away from the fault, to stall at the wall.
    2. The only open side, when the other is closed and the robot can still get round to
       it: a side is closed when an equipment wall lies on it (its direction more than 30°
       off the line of sight to the obstacle) nearer to the obstacle's surface than the
       robot needs to pass between them outside the protection boundary and steer there
       (margin + w/2 + 5 cm + ``PASS_GAP_SLACK_M``). Failure mode 4: the paper's "steer
       away from the obstacle" squeezed the robot into that gap. When the open side is
       across the obstacle's front, it is taken only if a turn that way at
       ``PASS_TURN_RADIUS_M`` sweeps the footprint past the obstacle with 5 cm to spare; else the natural side (a stall at the wall, not a contact: a
       generated world, seed 1000 no. 73, hit its obstacle crossing too late).
    3. The natural side, unless the obstacle is within ``PASS_TIE_DEG`` of dead ahead.
    4. The side whose full-lock turn leaves the more room (``turn_clearance_m``: left,
       right, from :func:`swept_turn_clearance_m`), when they differ by ``PASS_TURN_PREFER_M``
       or more: an obstacle dead ahead and near (a walker that stopped in front of the
       robot) is cleared by one turn and not the other, and the fault's side does not know
       which (issue 10, generated worlds: robots turning toward the fault's side met the
       obstacle the other turn cleared by 4-9 cm).
    5. The fault's side of the obstacle, sgn(θ_fault − θ_obs) with 0 read as left (the
       paper's Z cell, written relative to the obstacle so that turning does not flip it).

    ``walls`` are (distance m, bearing deg) of each equipment wall's nearest point, as for
    :func:`equipment_bearing_deg`. The controller keeps the side chosen until the robot is
    back in navigation, so that the obstacle's bearing swinging across 0 does not flip it.
    """
    natural = -1 if theta_obs_deg >= 0.0 else 1
    fault = 1 if theta_fault_deg - theta_obs_deg >= 0.0 else -1
    block = wrap_deg(theta_fault_deg - theta_obs_deg)
    reach = (radius_m + half_width_m + PASS_CLEARANCE_M) / max(centre_distance_m, 1e-9)
    half_angle = math.degrees(math.asin(min(1.0, reach)))
    if abs(block) >= half_angle + PASS_FAULT_CLEAR_DEG and (
            fault == natural or _can_cross(theta_obs_deg, centre_distance_m, radius_m, fault, half_width_m, half_length_m)):
        return fault
    needed = protection_margin_m + half_width_m + PASS_CLEARANCE_M + PASS_GAP_SLACK_M
    closed = {1: False, -1: False}
    for distance, bearing in walls:
        across = math.sin(math.radians(bearing - theta_obs_deg))
        gap = distance - centre_distance_m * math.cos(math.radians(theta_obs_deg - bearing)) - radius_m
        if abs(across) > 0.5 and gap < needed:
            closed[1 if across > 0.0 else -1] = True
    if closed[1] != closed[-1]:
        open_side = -1 if closed[1] else 1
        if open_side == natural or _can_cross(theta_obs_deg, centre_distance_m, radius_m, open_side,
                                              half_width_m, half_length_m):
            return open_side
    if abs(theta_obs_deg) >= PASS_TIE_DEG:
        return natural
    if turn_clearance_m is not None and abs(turn_clearance_m[0] - turn_clearance_m[1]) >= PASS_TURN_PREFER_M:
        return 1 if turn_clearance_m[0] > turn_clearance_m[1] else -1
    return fault


def _can_cross(theta_obs_deg: float, centre_distance_m: float, radius_m: float, side: int,
               half_width_m: float, half_length_m: float) -> bool:
    """Whether a turn toward ``side`` at PASS_TURN_RADIUS_M keeps the footprint 5 cm off the
    obstacle: the footprint's outermost corner sweeps a circle of radius
    hypot(R + w/2, l/2) about the turn's centre (robot frame (0, side·R))."""
    x = centre_distance_m * math.cos(math.radians(theta_obs_deg))
    y = centre_distance_m * math.sin(math.radians(theta_obs_deg))
    swept = math.hypot(PASS_TURN_RADIUS_M + half_width_m, half_length_m)
    return math.hypot(x, y - side * PASS_TURN_RADIUS_M) >= swept + radius_m + PASS_CLEARANCE_M



def dodge_clear_of_equipment_deg(dodge_deg: float, theta_boundary_deg: float, wall_near: bool, *,
                                 clearance_go_m: float, clearance_stop_m: float, needed_m: float) -> float:
    """θ_dodge kept out of near equipment (issue 10): a way out that moves the robot (not
    a braking sector, |θ_dodge| < 112.5°) within 90° of the near equipment's bearing is
    replaced by one the prediction checked: carry straight on (0°) if that keeps
    ``needed_m``, else brake (180°) if standing keeps more than carrying on; else it
    stands (equipment protection still holds the robot off the equipment).

    On generated worlds a robot beside a wall, with an obstacle passing on its open side,
    was sent toward the wall by the geometric way out (perpendicular to the obstacle's
    relative path): it ran into the protection boundary facing the equipment and stalled
    there while carrying straight on would have let the obstacle by.
    """
    if not wall_near or abs(dodge_deg) >= 112.5 or abs(wrap_deg(dodge_deg - theta_boundary_deg)) >= 90.0:
        return dodge_deg
    if clearance_go_m >= needed_m:
        return 0.0
    if clearance_stop_m > clearance_go_m:
        return 180.0
    return dodge_deg
