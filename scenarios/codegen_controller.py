"""The whole hierarchical controller as C: ``fuzzy-diag codegen rulebases/diagnostic_robot.yaml --to c``.

``generate_controller(hierarchy)`` returns the sources: one module per rule file (from
:func:`fuzzyspec.codegen.generate_c`, prefixed ``PREFIX_ROLE``) and ``PREFIX.h`` /
``PREFIX.c``, whose ``PREFIX_step(state, perception, decision)`` goes from sensed
quantities to the steering and traction command.

The C follows :mod:`scenarios.controller` function by function, in the same order and
under the same names (``PREFIX_ctl_fault_azimuth_deg`` for ``fault_azimuth_deg``, and so
``navigation_inputs``, ``obstacle_inputs``, ``priority_of``, ``_switch``; ``PREFIX_run_ROLE`` for
``_run``; ``PREFIX_step`` for ``decide``), and :mod:`scenarios.preprocessing` formula by
formula (:mod:`.codegen_preprocessing`), so that a change there is a change in the
same place here. Like ``_run``, a rule file gets exactly the inputs and signals it
declares, from a struct of every value the controller computes (``PREFIX_values``).
What the Python controller keeps between steps (the mode and since when, the side each
moving obstacle's path is passed on) is in ``PREFIX_state``, beside each rule file's held
outputs.
"""

from __future__ import annotations

import inspect
import math
import re
from dataclasses import dataclass
from fractions import Fraction

from fuzzyspec.codegen import generate_c
from fuzzyspec.codegen.c_text import Code, Numbers, Precision, ascii_text, block_comment, c_name
from fuzzyspec.codegen.module import check_prefix, file_digest, package_version

from . import codegen_preprocessing as pre_c
from . import preprocessing
from .hierarchy import READ, ROLES, SUPPLIED, Hierarchy
from .sensing import MICROPHONES

DEFAULT_MAX_OBSTACLES = 8
MAX_WALLS = 4  # a cell has four walls; any of them may be equipment (scenarios/world.py)
MODES = ("NAVIGATION", "AVOID_STATIC", "AVOID_DYNAMIC")  # controller.py NAVIGATION, AVOID_STATIC, AVOID_DYNAMIC
# Every value the controller computes for a rule file (controller.py builds them as dicts).
VALUES = tuple(f"I_{m}" for m in MICROPHONES) + (
    "theta_fault", "theta_boundary", "delta_theta", "d_boundary", "breached", "theta_obs", "theta_obs_v", "theta_dodge",
    "pass_side", "turn_clearance", "give_way", "steering_prev", "trend", "block", "steering_in", "traction_in")


class ControllerCodegenError(RuntimeError):
    """The hierarchy asks for something this C port does not compute yet."""


def rounded_above_threshold(threshold: float, digits: int) -> float:
    """The double T with ``x > T`` exactly when ``round(x, digits) > threshold`` (Python's round:
    the exact binary value, half to even), for ``threshold`` a multiple of 10**-digits: T is the
    largest double below the midpoint threshold + 10**-digits / 2 (no double equals it)."""
    midpoint = Fraction(str(threshold)) + Fraction(1, 2 * 10 ** digits)
    t = float(midpoint)
    return t if Fraction(t) < midpoint else math.nextafter(t, -math.inf)


@dataclass(frozen=True)
class ControllerC:
    prefix: str
    precision: Precision
    max_obstacles: int
    files: dict[str, str]   # file name -> text


def generate_controller(h: Hierarchy, *, prefix: str = "dr", precision: Precision = "double",
                        max_obstacles: int = DEFAULT_MAX_OBSTACLES) -> ControllerC:
    prefix = check_prefix(prefix)
    missing = sorted(set().union(*SUPPLIED.values()) - set(VALUES))
    if missing:
        raise ControllerCodegenError(f"the C controller does not compute {', '.join(missing)} yet "
                                     "(scenarios/codegen_controller.py VALUES and decide())")
    files: dict[str, str] = {}
    for role in ROLES:
        module = generate_c(h.systems[role], prefix=f"{prefix}_{role}", precision=precision)
        files[module.header_name] = module.header
        files[module.source_name] = module.source
    writer = _Writer(h, prefix, Numbers(precision), max_obstacles)
    writer.check()
    files[f"{prefix}.h"] = writer.header()
    files[f"{prefix}.c"] = writer.source()
    return ControllerC(prefix, precision, max_obstacles, files)


class _Writer:
    def __init__(self, h: Hierarchy, prefix: str, numbers: Numbers, max_obstacles: int):
        self.h, self.p, self.n, self.max = h, prefix, numbers, max_obstacles
        self.P = prefix.upper()
        self.R = f"{prefix}_real"

    def check(self) -> None:
        """What the C port knows of the hierarchy's choices (the schema allows no others today)."""
        mo = self.h.spec.moving_obstacles
        if mo.block not in ("fault_direction", "collision_course") or \
                mo.relative_to not in ("current_motion", "intended_motion"):  # pragma: no cover - the schema refuses
            raise ControllerCodegenError(f"moving_obstacles block '{mo.block}', relative_to '{mo.relative_to}'")

    def fill(self, text: str) -> str:
        """The templates' {p} {R} {P} {L:number} {m:function} {INF} {FORWARD} {SEARCH} placeholders."""
        text = re.sub(r"\{L:([-0-9.e]+)\}", lambda m: self.n.literal(float(m.group(1))), text)
        text = re.sub(r"\{m:([a-z0-9]+)\}", lambda m: self.n.math(m.group(1)), text)
        text = text.replace("{INF}", "HUGE_VALF" if self.n.precision == "float" else "HUGE_VAL")
        text = text.replace("{FORWARD}", self.n.literal(rounded_above_threshold(0.05, 6)))
        text = text.replace("{SEARCH}", "0" if self.n.precision == "float" else "1")
        return text.replace("{p}", self.p + "_").replace("{R}", self.R).replace("{P}", self.P)

    # -- the header ----------------------------------------------------------------------------
    def header(self) -> str:
        h, p, P, R = self.h, self.p, self.P, self.R
        code = Code()
        code.extend(block_comment([
            f"{h.spec.name}: the hierarchical fuzzy controller (scenarios/controller.py) as C.",
            f"Generated by fuzzy-diag {package_version()} (fuzzy-diag codegen --to c, {self.n.precision}) from "
            f"{h.source.name}, sha256 {file_digest(str(h.source))}, and its {len(ROLES)} rule files. Regenerate rather than edit.",
            "",
            f"{p}_init(&state) once, then each control step fill a {p}_perception and call "
            f"{p}_step(&state, &perception, &decision): decision.steering (rad) and decision.traction "
            "(m/s^2) are the command. SI units and radians in, as the simulator senses them. The state "
            "carries the switching hysteresis and the sides chosen to pass moving obstacles from step to "
            "step: one state per robot, steps in time order.",
        ]))
        code(f"#ifndef {P}_H", f"#define {P}_H", "")
        for role in ROLES:
            code(f'#include "{p}_{role}.h"')
        code("", "#ifdef __cplusplus", 'extern "C" {', "#endif", "")
        code(f"typedef {self.n.real} {R};", "")
        code(f"#ifndef {P}_MAX_OBSTACLES", f"#define {P}_MAX_OBSTACLES {self.max}", "#endif",
             f"#define {P}_MAX_WALLS {MAX_WALLS}  /* equipment walls: a cell has four */",
             f"#define {P}_MICROPHONES {len(MICROPHONES)}",
             f"#define {P}_TURN_SAMPLES {len(preprocessing.turn_samples(h.spec.turn_check.max_turn_deg, h.spec.turn_check.step_deg))}"
             "  /* turn_check's heading changes (preprocessing.turn_samples) */")
        code(*[f"#define {P}_{mode} {k}" for k, mode in enumerate(MODES)], "")
        code("/* One obstacle as sensed (scenarios/sensing.py ObstacleView). */").open("typedef struct")
        code(f"{R} velocity_x, velocity_y;  /* world, m/s */",
             f"{R} position_x, position_y;  /* centre, world, m */",
             f"{R} radius;                  /* m */",
             f"{R} centre_distance;         /* robot centre of mass to obstacle centre, m */",
             f"{R} clearance;               /* footprint to obstacle surface, m */",
             f"{R} bearing;                 /* rad, robot frame (0 ahead, + left) */",
             f"int id;                       /* 0 <= id < {P}_MAX_OBSTACLES, one per obstacle and the same every step:",
             "                               * breaks urgency ties, smaller first, and keys the side chosen to pass",
             "                               * it (the simulator: rank of the name) */")
        code.close(f" {p}_obstacle;")("")
        code("/* One equipment wall as sensed: its nearest point (scenarios/sensing.py WallView). */").open("typedef struct")
        code(f"{R} distance;  /* centre of mass to the wall, m */", f"{R} bearing;   /* rad, robot frame */")
        code.close(f" {p}_wall;")("")
        code("/* What the controller may use at one instant (scenarios/sensing.py Perception). */").open("typedef struct")
        code(f"{R} t;                        /* s, the time of the step (the switching hysteresis) */",
             f"{R} centre_x, centre_y;       /* own footprint centre (centre of mass), world, m */",
             f"{R} length, width;            /* own footprint, m, centred on the centre */",
             f"{R} heading;                  /* own heading, world, rad */",
             f"{R} velocity_x, velocity_y;   /* own velocity, world, m/s */",
             f"{R} intensity[{P}_MICROPHONES];  /* normalised I_j: {' '.join(MICROPHONES)} */",
             f"{R} equipment_distance;       /* m, centre of mass to the nearest equipment */",
             f"{R} equipment_bearing;        /* rad, robot frame, toward the nearest equipment point */",
             f"{R} boundary_distance;        /* m, centre of mass to the protection boundary (0 inside) */",
             "int n_walls;                  /* every equipment wall, nearest first (0: the nearest above only) */",
             f"{p}_wall wall[{P}_MAX_WALLS];",
             "int n_obstacles;", f"{p}_obstacle obstacle[{P}_MAX_OBSTACLES];")
        code.close(f" {p}_perception;")("")
        code("/* The crisp preprocessing of one obstacle and its urgency (controller.py ObstacleAssessment). */")
        code.open("typedef struct")
        code("int moving;", f"{R} distance, safety_radius, breached;",
             f"{R} theta_obs, theta_obs_v, trend, block;  /* deg */", f"{R} urgency;",
             f"{R} dodge;  /* deg, theta_dodge: the way out of a moving obstacle's path (0 when still) */",
             f"{R} carry_on;  /* m, the least gap carrying straight on, at v_max or as now (infinite: still, or drawing away) */",
             "int give_way;  /* closing on the robot, carrying on would meet it, standing still lets it by */")
        code.close(f" {p}_assessment;")("")
        code("/* What the controller decided and why (controller.py Decision) and the command. */").open("typedef struct")
        code(f"int mode;       /* {P}_NAVIGATION, {P}_AVOID_STATIC or {P}_AVOID_DYNAMIC */",
             "int priority;   /* index of the priority obstacle, -1 when there is none */",
             f"{R} theta_fault, theta_boundary, d_boundary, delta_theta, necessity;",
             f"{R} steering_deg;  /* the command (after equipment protection): front-wheel angle, deg */",
             f"{R} steering;      /* the same in rad */",
             f"{R} traction;      /* the command (after equipment protection): longitudinal acceleration, m/s^2 */",
             f"{R} mode_traction; /* what the mode's controller asked for, before equipment protection */",
             f"{p}_assessment assessment[{P}_MAX_OBSTACLES];")
        code.close(f" {p}_decision;")("")
        code("/* What the controller keeps between steps: the static radius, the mode and since when, the side",
             " * of each moving obstacle's path chosen (by id; +1, -1, 0: none), each rule file's last outputs",
             " * (what on_no_rule_fired: hold keeps). */")
        code.open("typedef struct")
        code(f"{R} r_safe_static;", f"int mode;", f"int has_since;", f"{R} since;",
             f"signed char dodge_side[{P}_MAX_OBSTACLES];",
             f"signed char pass_side[{P}_MAX_OBSTACLES];  /* still obstacles' side to pass on (by id; 0: none) */",
             f"{R} turn_cos[{P}_TURN_SAMPLES], turn_sin[{P}_TURN_SAMPLES];  /* turn_samples, for turn_check */",
             "int turn_count;", f"{R} steering_prev;  /* the last command's steering, deg (navigation's steering_prev) */",
             *[f"{p}_{role}_outputs {role};" for role in ROLES])
        code.close(f" {p}_state;")("")
        code(f"/* Return codes: 0, {P}_ERR_TOO_MANY_OBSTACLES, {P}_ERR_OBSTACLE_ID (an id out of range or twice),",
             f" * {P}_ERR_TOO_MANY_WALLS, or a rule file's code with its role number",
             f" * (1 + position in {', '.join(ROLES)}) above: code | (role << 12). */",
             f"#define {P}_ERR_TOO_MANY_OBSTACLES 1", f"#define {P}_ERR_OBSTACLE_ID 2",
             f"#define {P}_ERR_TOO_MANY_WALLS 3", f"#define {P}_ERROR_ROLE(code) ((code) >> 12)",
             f"#define {P}_ERROR_CODE(code) ((code) & 4095)", "",
             f"void {p}_init({p}_state *state);",
             f"unsigned {p}_state_size(void);  /* sizeof({p}_state), for bindings that hold it as bytes */",
             f"int {p}_step({p}_state *state, const {p}_perception *p, {p}_decision *d);",
             "", "#ifdef __cplusplus", "}", "#endif", "", f"#endif /* {P}_H */")
        return code.text()

    # -- the source ----------------------------------------------------------------------------
    def source(self) -> str:
        p, R = self.p, self.R
        code = Code()
        code.extend(block_comment([f"{self.h.spec.name}: the hierarchical controller (see {p}.h)."]))
        used = ("atan2", "fmod", "sqrt", "exp", "cos", "sin", "asin", "fabs", "rint", "copysign", "floor") + (
            ("hypot",) if self.n.precision == "float" else ("frexp", "ldexp"))
        code(f'#include "{p}.h"', f"#include <math.h>  /* {', '.join(self.n.math(f) for f in used)} */", "")
        code.extend(self._constants())
        code("", "/* -- scenarios/preprocessing.py ------------------------------------------------------------- */", "")
        code.extend(self.fill(pre_c.BASICS).split("\n"))
        code("", *self.fill(pre_c.HYPOT[self.n.precision]).split("\n"))
        for text in pre_c.FUNCTIONS.values():
            code("", *self.fill(text).split("\n"))
        code("", "/* -- scenarios/controller.py -------------------------------------------------------------- */", "")
        code("/* Every value the controller computes for a rule file (controller.py builds them as dicts). */")
        code.open("typedef struct")
        code(f"{R} {', '.join(c_name(v) for v in VALUES)};")
        code.close(f" {p}_values;")("")
        for k, role in enumerate(ROLES):
            code.extend(self._run(k, role))
            code("")
        code.extend(self.fill(_CONTROLLER).split("\n"))
        return code.text()

    def _constants(self) -> list[str]:
        s, sw, mo, eq = self.h.safety, self.h.switching, self.h.spec.moving_obstacles, self.h.spec.equipment
        tc = self.h.spec.turn_check
        lit, P = self.n.literal, self.P
        # controller._switch's 1e-9 s absorbs the rounding of t = k * step; a float t has steps of
        # up to 3e-5 s in a 256 s run, so the float build allows a millisecond.
        slack = 1e-3 if self.n.precision == "float" else 1e-9
        rows = [("AVOID_THRESHOLD", sw.avoid_threshold, "switching.avoid_threshold (T_avoid)"),
                ("RELEASE_THRESHOLD", sw.release_threshold, "switching.release_threshold (leave avoidance below)"),
                ("MIN_DWELL_S", sw.min_dwell_s, "switching.min_dwell_s (no leaving a mode before)"),
                ("DWELL_SLACK_S", slack, "the dwell counts as served this much early: the rounding of t"),
                ("MOVING_SPEED_THRESHOLD_MPS", sw.moving_speed_threshold_mps, "switching.moving_speed_threshold_mps"),
                ("ESCAPE_MARGIN_M", sw.escape_margin_m, "switching.escape_margin_m (avoid when the better full-lock turn leaves less)"),
                ("COURSE_MARGIN_M", sw.course_margin_m, "switching.course_margin_m (avoid a moving obstacle the carry-on prediction passes within)"),
                ("DODGE_CLEARANCE_M", mo.dodge_clearance_m, "moving_obstacles.dodge_clearance_m"),
                ("DODGE_HORIZON_S", mo.dodge_horizon_s, "moving_obstacles.dodge_horizon_s"),
                ("DODGE_TIE_M", mo.dodge_tie_m, "moving_obstacles.dodge_tie_m"),
                ("DODGE_WALL_NEAR_M", mo.dodge_wall_near_m, "moving_obstacles.dodge_wall_near_m"),
                ("V_MAX_MPS", s.v_max_mps, "safety_boundary.v_max_mps"),
                ("A_MAX_MPS2", s.a_max_mps2, "safety_boundary.a_max_mps2"),
                ("T_DELAY_S", s.t_delay_s, "safety_boundary.t_delay_s"),
                ("SENSOR_ERROR_M", s.sensor_error_m, "safety_boundary.sensor_error_m"),
                ("K_S", s.k_s, "safety_boundary.k_s"),
                ("BEARING_BLEND_M", eq.bearing_blend_m, "equipment.bearing_blend_m (theta_boundary across corners)"),
                ("NO_OBSTACLE_BEARING_DEG", 180.0, "equipment_protection's theta_obs in navigation"),
                ("PROTECTION_MARGIN_M", eq.protection_margin_m, "equipment.protection_margin_m (static_pass_side)"),
                ("PASS_CLEARANCE_M", preprocessing.PASS_CLEARANCE_M, "preprocessing.PASS_CLEARANCE_M"),
                ("PASS_GAP_SLACK_M", preprocessing.PASS_GAP_SLACK_M, "preprocessing.PASS_GAP_SLACK_M"),
                ("PASS_FAULT_CLEAR_DEG", preprocessing.PASS_FAULT_CLEAR_DEG, "preprocessing.PASS_FAULT_CLEAR_DEG"),
                ("PASS_TIE_DEG", preprocessing.PASS_TIE_DEG, "preprocessing.PASS_TIE_DEG"),
                ("PASS_TURN_RADIUS_M", preprocessing.PASS_TURN_RADIUS_M, "preprocessing.PASS_TURN_RADIUS_M"),
                ("PASS_TURN_PREFER_M", preprocessing.PASS_TURN_PREFER_M, "preprocessing.PASS_TURN_PREFER_M"),
                ("TURNING_RADIUS_M", tc.turning_radius_m, "turn_check.turning_radius_m"),
                ("REAR_AXLE_BEHIND_CENTRE_M", tc.rear_axle_behind_centre_m, "turn_check.rear_axle_behind_centre_m"),
                ("TURN_MAX_DEG", tc.max_turn_deg, "turn_check.max_turn_deg"),
                ("TURN_STEP_DEG", tc.step_deg, "turn_check.step_deg")]
        lines = [f"/* From {ascii_text(self.h.source.name)}. */"]
        lines += [f"#define {P}_{name} {lit(value)}  /* {note} */" for name, value, note in rows]
        flags = [("D_OBS_IS_CLEARANCE", s.distance == "clearance", f"safety_boundary.distance: {s.distance}"),
                 ("BLOCK_IS_COLLISION_COURSE", mo.block == "collision_course", f"moving_obstacles.block: {mo.block}"),
                 ("RELATIVE_TO_INTENDED_MOTION", mo.relative_to == "intended_motion",
                  f"moving_obstacles.relative_to: {mo.relative_to}")]
        lines += [f"#define {P}_{name} {int(on)}  /* {note} */" for name, on, note in flags]
        samples = inspect.signature(preprocessing.predicted_clearance_m).parameters["samples"].default
        lines.append(f"#define {P}_CLEARANCE_SAMPLES {samples}  /* predicted_clearance_m's samples (its default) */")
        return lines

    def _run(self, k: int, role: str) -> list[str]:
        """controller.py _run(role, values): exactly the inputs and signals the file declares."""
        p, fis = self.p, self.h.systems[role]
        wanted = fis.input_names + fis.signal_names
        code = Code()
        code(f"/* _run('{role}', values): {fis.name}, {', '.join(wanted)} -> {', '.join(fis.output_names)} */")
        code.open(f"static int {p}_run_{role}({p}_state *s, const {p}_values *v)")
        code(f"{p}_{role}_inputs in;", "int code;")
        code.extend(f"in.{c_name(name)} = v->{c_name(name)};" for name in wanted)
        code(f"code = {p}_{role}_evaluate(&in, &s->{role});", f"return code ? code | ({k + 1} << 12) : 0;")
        code.close()
        missing = sorted(READ[role] - set(fis.output_names))
        if missing:  # pragma: no cover - the hierarchy loader refuses this first
            raise ControllerCodegenError(f"{role} has no output {', '.join(missing)}")
        return code.lines


# controller.py, function by function. {p}/{R}/{P} are filled by _Writer.fill.
_CONTROLLER = """\
/* fault_azimuth_deg: theta_fault from the 16 normalised intensities */
static int {p}ctl_fault_azimuth_deg({p}state *s, const {p}perception *p, {p}values *v, {R} *theta_fault)
{
    int code;
""" + "".join(f"    v->I_{m} = p->intensity[{k}];\n" for k, m in enumerate(MICROPHONES)) + """\
    code = {p}run_fault_azimuth(s, v);
    *theta_fault = s->fault_azimuth.theta_fault;
    return code;
}

/* navigation_inputs: theta_fault, theta_boundary (blended across corners), delta_theta, d_boundary,
 * steering_prev (the last command's steering) */
static void {p}ctl_navigation_inputs(const {p}state *s, const {p}perception *p, {R} theta_fault, {p}values *v)
{
    {p}wall nearest;
    nearest.distance = p->equipment_distance;
    nearest.bearing = p->equipment_bearing;
    v->theta_fault = theta_fault;
    v->theta_boundary = p->n_walls > 0 ? {p}equipment_bearing_deg(p->wall, p->n_walls, {P}_BEARING_BLEND_M)
                                       : {p}equipment_bearing_deg(&nearest, 1, {P}_BEARING_BLEND_M);
    v->delta_theta = {p}delta_theta_deg(theta_fault, v->theta_boundary);
    v->d_boundary = p->boundary_distance;
    v->steering_prev = s->steering_prev;
}

/* _on_course: carrying on would pass within COURSE_MARGIN_M (never with the margin 0: off) */
static int {p}ctl_on_course({R} carry_on)
{
    return {P}_COURSE_MARGIN_M > {L:0} && carry_on < {P}_COURSE_MARGIN_M;
}

/* obstacle_inputs: breached level, trend and block angles of one obstacle, the way out of a
 * moving one's path (keeping the side chosen, by id, in the state), then its urgency */
static int {p}ctl_obstacle_inputs({p}state *s, const {p}perception *p, const {p}obstacle *o, const {p}values *nav,
                                {p}assessment *a)
{
    {p}values v;
    {R} v_rel, own_vx, own_vy, intended_vx, intended_vy, apart_x, apart_y, clearance_go, clearance_stop;
    {R} now_vx, now_vy, clearance_now, closing;
    int code, side;
    a->moving = {p}norm(o->velocity_x, o->velocity_y) >= {P}_MOVING_SPEED_THRESHOLD_MPS;
    a->distance = {P}_D_OBS_IS_CLEARANCE ? o->clearance : o->centre_distance;
    a->theta_obs = {p}degrees(o->bearing);
    a->block = {p}block_angle_deg(nav->theta_fault, a->theta_obs);
    a->dodge = {L:0};
    a->carry_on = {INF};
    a->give_way = 0;
    if (a->moving) {
        v_rel = {p}relative_speed_mps(o->velocity_x, o->velocity_y, p->velocity_x, p->velocity_y);
        a->safety_radius = {p}dynamic_safety_radius_m(s->r_safe_static, {P}_K_S, v_rel, {P}_A_MAX_MPS2);
        intended_vx = {P}_V_MAX_MPS * {m:cos}(p->heading);
        intended_vy = {P}_V_MAX_MPS * {m:sin}(p->heading);
        own_vx = {P}_RELATIVE_TO_INTENDED_MOTION ? intended_vx : p->velocity_x;
        own_vy = {P}_RELATIVE_TO_INTENDED_MOTION ? intended_vy : p->velocity_y;
        a->trend = {p}dynamic_trend_deg({p}velocity_direction_deg(o->velocity_x - own_vx, o->velocity_y - own_vy,
                                                                p->heading), a->theta_obs);
        a->theta_obs_v = {p}velocity_direction_deg(o->velocity_x, o->velocity_y, p->heading);
        if ({P}_BLOCK_IS_COLLISION_COURSE) a->block = {p}collision_course_deg(a->trend);
        apart_x = p->centre_x - o->position_x;
        apart_y = p->centre_y - o->position_y;
        clearance_go = {p}predicted_clearance_m(apart_x, apart_y, o->velocity_x - intended_vx,
                                                o->velocity_y - intended_vy, p->heading, o->radius, p->length,
                                                p->width, {P}_DODGE_HORIZON_S, {P}_CLEARANCE_SAMPLES);
        clearance_stop = {p}predicted_clearance_m(apart_x, apart_y, o->velocity_x, o->velocity_y, p->heading,
                                                  o->radius, p->length, p->width, {P}_DODGE_HORIZON_S,
                                                  {P}_CLEARANCE_SAMPLES);
        a->dodge = {p}dodge_direction_deg(apart_x, apart_y, o->velocity_x, o->velocity_y, intended_vx, intended_vy,
                                          p->heading, clearance_go, clearance_stop, {P}_DODGE_CLEARANCE_M,
                                          {P}_DODGE_TIE_M, nav->theta_fault, nav->theta_boundary,
                                          nav->d_boundary < {P}_DODGE_WALL_NEAR_M, s->dodge_side[o->id], &side);
        s->dodge_side[o->id] = (signed char)side;
        /* _carry_on: at v_max and at the current velocity, each while the obstacle closes */
        if (apart_x * (o->velocity_x - intended_vx) + apart_y * (o->velocity_y - intended_vy) > {L:0})
            a->carry_on = clearance_go;
        now_vx = o->velocity_x - p->velocity_x;
        now_vy = o->velocity_y - p->velocity_y;
        if (apart_x * now_vx + apart_y * now_vy > {L:0}) {
            clearance_now = {p}predicted_clearance_m(apart_x, apart_y, now_vx, now_vy, p->heading, o->radius,
                                                     p->length, p->width, {P}_DODGE_HORIZON_S, {P}_CLEARANCE_SAMPLES);
            a->carry_on = {p}pymin(a->carry_on, clearance_now);
        }
        /* _give_way */
        closing = apart_x * o->velocity_x + apart_y * o->velocity_y;
        a->give_way = {p}ctl_on_course(a->carry_on) && clearance_stop >= {P}_DODGE_CLEARANCE_M && {L:0} < closing
                      && closing < {P}_DODGE_HORIZON_S * (o->velocity_x * o->velocity_x + o->velocity_y * o->velocity_y);
        a->dodge = {p}dodge_clear_of_equipment_deg(a->dodge, nav->theta_boundary,
                                                   nav->d_boundary < {P}_DODGE_WALL_NEAR_M, clearance_go,
                                                   clearance_stop, {P}_DODGE_CLEARANCE_M);
    } else {
        a->safety_radius = s->r_safe_static;
        a->trend = {p}static_trend_deg(a->theta_obs);
        a->theta_obs_v = {L:0};
    }
    a->breached = {p}breached_level(a->distance, a->safety_radius);
    v.breached = a->breached;
    v.trend = a->trend;
    v.block = a->block;
    code = {p}run_urgency(s, &v);
    a->urgency = s->urgency.urgency;
    return code;
}

/* _swept: swept_turn_clearance_m for obstacle o, a full-lock turn toward side */
static {R} {p}ctl_swept(const {p}state *s, const {p}perception *p, const {p}obstacle *o, int side)
{
    return {p}swept_turn_clearance_m(p->centre_x - o->position_x, p->centre_y - o->position_y, p->heading, o->radius,
                                     p->length, p->width, side, {P}_TURNING_RADIUS_M, {P}_REAR_AXLE_BEHIND_CENTRE_M,
                                     s->turn_cos, s->turn_sin, s->turn_count);
}

/* _turn_clearance: what a full-lock turn toward the avoided obstacle's side leaves */
static {R} {p}ctl_turn_clearance(const {p}state *s, const {p}perception *p, const {p}obstacle *o,
                                const {p}assessment *a)
{
    return {p}ctl_swept(s, p, o, a->theta_obs >= {L:0} ? 1 : -1);
}

/* _pass_side: the side to pass the avoided still obstacle on, chosen once (by id) and kept */
static {R} {p}ctl_pass_side({p}state *s, const {p}perception *p, const {p}obstacle *o, const {p}assessment *a,
                           const {p}values *nav)
{
    if (!s->pass_side[o->id]) {
        s->pass_side[o->id] = (signed char){p}static_pass_side(a->theta_obs, nav->theta_fault, o->centre_distance,
                                                              o->radius, p->wall, p->n_walls, p->width / {L:2},
                                                              p->length / {L:2}, {P}_PROTECTION_MARGIN_M,
                                                              {p}ctl_swept(s, p, o, 1), {p}ctl_swept(s, p, o, -1));
    }
    return ({R})s->pass_side[o->id];
}

/* _escape: the room the better of the two full-lock turns leaves past the priority obstacle;
 * infinite when there is none, when it moves, when it is abeam or behind, or with the margin 0 */
static {R} {p}ctl_escape(const {p}state *s, const {p}perception *p, const {p}obstacle *o, const {p}assessment *a)
{
    {R} left, right;
    if ({P}_ESCAPE_MARGIN_M <= {L:0} || !a || a->moving || {m:fabs}(a->theta_obs) >= {L:90}) return {INF};
    left = {p}ctl_swept(s, p, o, 1);
    right = {p}ctl_swept(s, p, o, -1);
    return {p}pymax(left, right);
}

/* priority_of: the most urgent obstacle; ties: the smaller breached level, then the id */
static int {p}ctl_priority_of(const {p}assessment *a, const {p}obstacle *o, int n)
{
    int k, best = -1;
    for (k = 0; k < n; k++) {
        if (best < 0 || a[k].urgency > a[best].urgency
            || (a[k].urgency == a[best].urgency && (a[k].breached < a[best].breached
                || (a[k].breached == a[best].breached && o[k].id < o[best].id)))) {
            best = k;
        }
    }
    return best;
}

/* _switch: T_avoid to enter avoidance, release_threshold to leave it, an escape below
 * ESCAPE_MARGIN_M or a moving priority obstacle's carry-on prediction below COURSE_MARGIN_M
 * enters or holds it too, no change before min_dwell_s in the current mode;
 * avoidance starts at once, going back to navigation waits out the dwell unless there is
 * nothing left to avoid, and forgets the sides chosen */
static int {p}ctl_switch({p}state *s, {R} t, {R} necessity, const {p}assessment *priority, {R} escape)
{
    int k, wanted = {P}_NAVIGATION, avoiding = s->mode != {P}_NAVIGATION, dwelt;
    if (priority && (necessity >= (avoiding ? {P}_RELEASE_THRESHOLD : {P}_AVOID_THRESHOLD)
                     || escape < {P}_ESCAPE_MARGIN_M || {p}ctl_on_course(priority->carry_on))) {
        wanted = priority->moving ? {P}_AVOID_DYNAMIC : {P}_AVOID_STATIC;
    }
    dwelt = !s->has_since || t - s->since >= {P}_MIN_DWELL_S - {P}_DWELL_SLACK_S;
    if (wanted != s->mode && (wanted != {P}_NAVIGATION || dwelt || !priority)) {
        s->mode = wanted;
        s->since = t;
        s->has_since = 1;
        if (wanted == {P}_NAVIGATION) {
            for (k = 0; k < {P}_MAX_OBSTACLES; k++) s->dodge_side[k] = s->pass_side[k] = 0;
        }
    } else if (!s->has_since) {
        s->since = t;
        s->has_since = 1;
    }
    return s->mode;
}

/* The ids: each in [0, MAX_OBSTACLES) and none twice (they key the state's dodge sides) */
static int {p}ctl_ids_ok(const {p}perception *p)
{
    int j, k;
    for (k = 0; k < p->n_obstacles; k++) {
        if (p->obstacle[k].id < 0 || p->obstacle[k].id >= {P}_MAX_OBSTACLES) return 0;
        for (j = 0; j < k; j++) if (p->obstacle[j].id == p->obstacle[k].id) return 0;
    }
    return 1;
}

/* HierarchicalController.__init__: the static safety radius, navigation, no side chosen, the held outputs */
void {p}init({p}state *s)
{
    int k;
    s->r_safe_static = {p}static_safety_radius_m({P}_V_MAX_MPS, {P}_A_MAX_MPS2, {P}_T_DELAY_S, {P}_SENSOR_ERROR_M);
    s->mode = {P}_NAVIGATION;
    s->has_since = 0;
    s->since = {L:0};
    for (k = 0; k < {P}_MAX_OBSTACLES; k++) s->dodge_side[k] = s->pass_side[k] = 0;
    s->steering_prev = {L:0};
    s->turn_count = {p}turn_samples({P}_TURN_MAX_DEG, {P}_TURN_STEP_DEG, s->turn_cos, s->turn_sin, {P}_TURN_SAMPLES);
""" + "".join(f"    {{p}}{role}_reset(&s->{role});\n" for role in ROLES) + """}

unsigned {p}state_size(void) { return (unsigned)sizeof({p}state); }

/* decide: one control step */
int {p}step({p}state *s, const {p}perception *p, {p}decision *d)
{
    {p}values nav, values;
    const {p}assessment *priority = 0;
    {R} theta_fault, steering, traction, giving_way = {L:0};
    int k, code, mode;
    if (p->n_obstacles < 0 || p->n_obstacles > {P}_MAX_OBSTACLES) return {P}_ERR_TOO_MANY_OBSTACLES;
    if (p->n_walls < 0 || p->n_walls > {P}_MAX_WALLS) return {P}_ERR_TOO_MANY_WALLS;
    if (!{p}ctl_ids_ok(p)) return {P}_ERR_OBSTACLE_ID;
    code = {p}ctl_fault_azimuth_deg(s, p, &nav, &theta_fault);
    if (code) return code;
    {p}ctl_navigation_inputs(s, p, theta_fault, &nav);
    for (k = 0; k < p->n_obstacles; k++) {
        code = {p}ctl_obstacle_inputs(s, p, &p->obstacle[k], &nav, &d->assessment[k]);
        if (code) return code;
    }
    d->priority = {p}ctl_priority_of(d->assessment, p->obstacle, p->n_obstacles);
    d->necessity = {L:0};
    if (d->priority >= 0) {
        priority = &d->assessment[d->priority];
        values.breached = priority->breached;
        values.trend = priority->trend;
        values.block = priority->block;
        code = {p}run_necessity(s, &values);
        if (code) return code;
        d->necessity = s->necessity.necessity;
    }
    mode = {p}ctl_switch(s, p->t, d->necessity, priority,
                         priority ? {p}ctl_escape(s, p, &p->obstacle[d->priority], priority) : {INF});
    /* navigation's and static avoidance's give_way: some obstacle to let by */
    for (k = 0; k < p->n_obstacles; k++) if (d->assessment[k].give_way) giving_way = {L:1};
    if (mode == {P}_NAVIGATION) {
        values = nav;
        values.give_way = giving_way;
        code = {p}run_navigation(s, &values);
        steering = s->navigation.steering;
        traction = s->navigation.traction;
    } else {  /* avoiding: there is a priority obstacle (_switch leaves avoidance when there is none) */
        values = nav;
        values.breached = priority->breached;
        values.theta_obs = priority->theta_obs;
        values.theta_obs_v = priority->theta_obs_v;
        values.theta_dodge = priority->dodge;
        values.pass_side = {L:0};
        values.turn_clearance = {L:0};
        values.give_way = {L:0};
        if (mode == {P}_AVOID_DYNAMIC) {
            code = {p}run_dynamic_avoidance(s, &values);
            steering = s->dynamic_avoidance.steering;
            traction = s->dynamic_avoidance.traction;
        } else {
            values.pass_side = {p}ctl_pass_side(s, p, &p->obstacle[d->priority], priority, &nav);
            values.turn_clearance = {p}ctl_turn_clearance(s, p, &p->obstacle[d->priority], priority);
            values.give_way = giving_way;
            code = {p}run_static_avoidance(s, &values);
            steering = s->static_avoidance.steering;
            traction = s->static_avoidance.traction;
        }
    }
    if (code) return code;
    /* equipment_protection, the last stage: the mode's command in, the command out */
    values = nav;
    values.steering_in = steering;
    values.traction_in = traction;
    values.theta_obs = mode == {P}_NAVIGATION ? {P}_NO_OBSTACLE_BEARING_DEG : priority->theta_obs;
    code = {p}run_equipment_protection(s, &values);
    if (code) return code;
    d->mode = mode;
    d->theta_fault = theta_fault;
    d->theta_boundary = nav.theta_boundary;
    d->d_boundary = nav.d_boundary;
    d->delta_theta = nav.delta_theta;
    d->steering_deg = s->equipment_protection.steering;
    d->traction = s->equipment_protection.traction;
    d->mode_traction = traction;
    d->steering = {p}radians(d->steering_deg);
    s->steering_prev = d->steering_deg;
    return 0;
}"""
