"""The whole controller as C: step by step against controller.py, closed loop on Section 6.

The closed-loop check runs every scenario under scenarios/paper/ twice, with the Python
controller and with ``controller: {kind: c}``; each pair must end the same way and within
1 mm of each other (in double the runs are the same to the bit today, so any drift shows).
Step by step, the C decides what controller.py decides on the worlds of issue 10's failure
modes too (hysteresis, the protection stage, dodging moving obstacles, corners); each C twin
of a preprocessing formula returns Python's bits on random inputs.
"""

from __future__ import annotations

import ctypes
import inspect
import math
import re
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest
from typer.testing import CliRunner

from fuzzy_diag.cli.main import app
from fuzzy_diag.scenarios import catalog, codegen_preprocessing, preprocessing, runner, world
from fuzzy_diag.scenarios.c_controller import CController
from fuzzy_diag.scenarios.codegen_controller import generate_controller, rounded_above_threshold
from fuzzy_diag.scenarios.controller import HierarchicalController
from fuzzy_diag.scenarios.hierarchy import ROLES, load_hierarchy
from fuzzyspec import EvaluationError, SpecError
from fuzzyspec.codegen.compiler import have_compiler

needs_cc = pytest.mark.skipif(not have_compiler(), reason="no C compiler on this machine (set $CC or install "
                                                          "gcc/clang): the generated controller cannot be built here")
PAPER = [name for name in catalog.names() if name.startswith("paper/")]
FAILURE_MODES = sorted((Path(__file__).parent / "data" / "failure_modes").glob("*.yaml"))
STAGES = Path(__file__).parent / "data" / "codegen_controller"   # generated worlds where issue 10's stages act


def test_every_preprocessing_formula_the_controller_calls_has_its_c_twin():
    """A formula controller.py starts to use without its C twin would be missing from the C."""
    from fuzzy_diag.scenarios import controller

    called = set(re.findall(r"\bpre\.(\w+)\(", inspect.getsource(controller)))
    assert called and called <= set(codegen_preprocessing.FUNCTIONS), called - set(codegen_preprocessing.FUNCTIONS)
    for name in codegen_preprocessing.FUNCTIONS:  # and each twin stands for a Python formula of that name
        assert callable(getattr(preprocessing, name))


def test_the_controller_sources_are_the_rule_files_and_the_step(tmp_path):
    h = load_hierarchy("builtin:diagnostic_robot")
    code = generate_controller(h, prefix="robot", max_obstacles=4)
    assert sorted(code.files) == sorted([f"robot_{r}.{x}" for r in ROLES for x in "ch"] + ["robot.h", "robot.c"])
    header = code.files["robot.h"]
    assert "int robot_step(robot_state *state, const robot_perception *p, robot_decision *d);" in header
    assert "#define ROBOT_MAX_OBSTACLES 4" in header
    source = code.files["robot.c"]
    for line in ("#define ROBOT_AVOID_THRESHOLD 0.5", "#define ROBOT_RELEASE_THRESHOLD 0.4", "#define ROBOT_MIN_DWELL_S 1.0",
                 "#define ROBOT_BEARING_BLEND_M 0.15", "#define ROBOT_DODGE_TIE_M 0.1",
                 "#define ROBOT_BLOCK_IS_COLLISION_COURSE 1", "#define ROBOT_RELATIVE_TO_INTENDED_MOTION 1"):
        assert line in source, line   # the hierarchy file's numbers and choices, not the C's own
    assert "robot_run_equipment_protection(s, &values)" in source


def test_the_hierarchys_choices_reach_the_c(tmp_path):
    """moving_obstacles.block / relative_to and the thresholds are read from the file, not built in."""
    h = load_hierarchy("builtin:diagnostic_robot", overrides=["hierarchy.moving_obstacles.block=fault_direction",
                                                    "hierarchy.moving_obstacles.relative_to=current_motion",
                                                    "hierarchy.switching.min_dwell_s=2.5"])
    source = generate_controller(h).files["dr.c"]
    assert "#define DR_BLOCK_IS_COLLISION_COURSE 0" in source
    assert "#define DR_RELATIVE_TO_INTENDED_MOTION 0" in source
    assert "#define DR_MIN_DWELL_S 2.5" in source


def _close(a: float, b: float, scale: float = 1.0) -> bool:
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12 * scale)


def _same_steps(path: Path, steps: int, seen: dict[str, int]) -> None:
    """Drive the world with the Python controller; at every step the C must decide the same."""
    sim = runner.Simulation(world.load_world(path))
    c, python = CController(sim.hierarchy), HierarchicalController(sim.hierarchy)
    avoid, release = sim.hierarchy.switching.avoid_threshold, sim.hierarchy.switching.release_threshold
    for k in range(steps):
        p = sim.perceive()
        (cc, dc), (cp, dp) = c.decide(p), python.decide(p)
        where = (path.stem, k)
        assert (dc.mode, dc.priority) == (dp.mode, dp.priority), where
        assert _close(cc.steering, cp.steering) and _close(cc.acceleration, cp.acceleration, 0.01), where
        assert _close(dc.mode_traction, dp.mode_traction, 0.01), where
        assert _close(dc.theta_boundary, dp.theta_boundary, 100) and _close(dc.necessity, dp.necessity, 0.001), where
        for a, b in zip(dc.assessments, dp.assessments):
            assert (a.name, a.moving) == (b.name, b.moving), where
            assert _close(a.urgency, b.urgency, 0.001) and _close(a.trend, b.trend, 100), where
            assert _close(a.block, b.block, 100) and _close(a.dodge, b.dodge, 100), where
        seen[dp.mode] = seen.get(dp.mode, 0) + 1
        seen["protection changed the traction"] = seen.get("protection changed the traction", 0) + (
            dp.traction != dp.mode_traction)
        seen["held in avoidance by the hysteresis"] = seen.get("held in avoidance by the hysteresis", 0) + (
            dp.mode != "navigation" and dp.necessity < avoid)
        seen["held by the dwell below release"] = seen.get("held by the dwell below release", 0) + (
            dp.mode != "navigation" and dp.necessity < release)
        seen["a moving obstacle dodged"] = seen.get("a moving obstacle dodged", 0) + (
            dp.mode == "avoid_dynamic" and any(a.dodge != 0.0 for a in dp.assessments))
        seen["corner blend"] = seen.get("corner blend", 0) + (
            abs(dp.theta_boundary - math.degrees(p.equipment.bearing)) > 1.0)
        if sim.fault_distance() <= 0.3:
            break
        sim.robot.step(cp, sim.world.step)
        sim.t = (k + 1) * sim.world.step


@needs_cc
def test_each_step_decides_what_the_python_controller_decides(monkeypatch):
    seen: dict[str, int] = {"the committed side settled a tie": 0}
    dodge = preprocessing.dodge_direction_deg

    def counting(*args, committed=None, **kwargs):   # where the state's memory of a side mattered
        result = dodge(*args, committed=committed, **kwargs)
        if committed is not None and result != dodge(*args, committed=None, **kwargs):
            seen["the committed side settled a tie"] += 1
        return result

    monkeypatch.setattr(preprocessing, "dodge_direction_deg", counting)
    _same_steps(catalog.resolve("builtin:paper/multi-1"), 800, seen)
    for path in FAILURE_MODES:
        _same_steps(path, 800, seen)
    _same_steps(STAGES / "committed_side_and_protection.yaml", 1400, seen)
    _same_steps(STAGES / "dwell.yaml", 100, seen)
    assert {"navigation", "avoid_static", "avoid_dynamic"} <= set(seen)   # every branch of decide was taken ...
    missing = [what for what, n in seen.items() if n == 0]
    assert not missing, missing                                              # ... and every issue-10 stage acted


def _both(name: str) -> tuple[str, tuple[str, float], tuple[str, float]]:
    path = catalog.resolve(f"builtin:{name}")
    ends = []
    for kind in ("fuzzy", "c"):
        result = runner.run(world.load_world(path, [f"controller.kind={kind}"]))
        ends.append((result.outcome, result.final_fault_distance))
    return name, ends[0], ends[1]


@needs_cc
def test_every_section_6_scenario_ends_the_same_with_the_c_controller():
    CController(load_hierarchy("builtin:diagnostic_robot"))  # build once, before the workers look for it
    with ProcessPoolExecutor(2) as pool:
        results = list(pool.map(_both, PAPER))
    assert len(results) == 17
    for name, (outcome, distance), (c_outcome, c_distance) in results:
        assert c_outcome == outcome, name
        assert abs(c_distance - distance) <= 1e-3, (name, distance, c_distance)


def test_without_a_compiler_kind_c_says_so_in_one_line(monkeypatch):
    monkeypatch.setenv("CC", "no-such-compiler-anywhere")
    result = CliRunner().invoke(app, ["simulate", "builtin:paper/nav-a", "--set", "controller.kind=c", "-q"])
    assert result.exit_code == 1
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and "needs a C compiler" in lines[0] and "nav-a.yaml" in lines[0]


def test_precision_is_a_setting_of_kind_c_only(tmp_path):
    with pytest.raises(SpecError, match="'precision' is a setting of controller kind 'c'"):
        world.load_world(catalog.resolve("builtin:paper/nav-a"), ["controller.precision=float"])


@needs_cc
def test_obstacle_ids_must_be_small_and_distinct():
    sim = runner.Simulation(world.load_world(catalog.resolve("builtin:paper/multi-1")))
    c = CController(sim.hierarchy, max_obstacles=4)
    p = sim.perceive()
    c.decide(p)
    c._p.obstacle[1].id = c._p.obstacle[0].id   # noqa: SLF001 - the binding's struct, as dr_step sees it
    code = c._step(ctypes.byref(c._state), ctypes.byref(c._p), ctypes.byref(c._d))  # noqa: SLF001
    assert code == 2 and "given twice" in c._error(code)  # noqa: SLF001
    c._p.obstacle[1].id = 4   # noqa: SLF001 - not below DR_MAX_OBSTACLES
    assert c._step(ctypes.byref(c._state), ctypes.byref(c._p), ctypes.byref(c._d)) == 2  # noqa: SLF001


@needs_cc
def test_too_many_obstacles_for_the_build_is_an_error():
    sim = runner.Simulation(world.load_world(catalog.resolve("builtin:paper/multi-1")))
    c = CController(sim.hierarchy, max_obstacles=1)
    with pytest.raises(EvaluationError, match="at most 1"):
        c.decide(sim.perceive())


def test_codegen_of_the_hierarchy_writes_every_file(tmp_path):
    result = CliRunner().invoke(app, ["codegen", "builtin:diagnostic_robot", "--to", "c", "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert len(list(tmp_path.iterdir())) == 2 * len(ROLES) + 2 and (tmp_path / "dr.c").is_file()


@needs_cc
def test_a_c_run_says_so_in_its_provenance():
    result = runner.run(world.load_world(catalog.resolve("builtin:paper/nav-a"),
                                         ["controller.kind=c", "controller.precision=float"]))
    record = result.metrics["provenance"]
    assert (record["controller"], record["precision"]) == ("c", "float")
    assert "generated C" in record["note"] and record["rule_files"]["navigation"]["sha256"]


# -- the twins, formula by formula -----------------------------------------------------------------
_TWINS = """\
#include "dr_source.inc"
double twin_hypot(double x, double y) { return dr_pyhypot(x, y); }
double twin_equipment_bearing_deg(const double *distance, const double *bearing, int n, double blend)
{
    dr_wall walls[DR_MAX_WALLS];
    int k;
    for (k = 0; k < n; k++) {
        walls[k].distance = distance[k];
        walls[k].bearing = bearing[k];
    }
    return dr_equipment_bearing_deg(walls, n, blend);
}
double twin_collision_course_deg(double trend) { return dr_collision_course_deg(trend); }
double twin_predicted_clearance_m(const double *a)
{
    return dr_predicted_clearance_m(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], 41);
}
double twin_gap_at(double x0, double y0, double radius, int exact, double *slack)
{
    return dr_gap_at(x0, y0, 0.0, 0.0, 0.2145, 0.095, radius, 0.0, exact, slack);
}
double twin_dodge_direction_deg(const double *a, int wall_near, int committed, int *side)
{
    return dr_dodge_direction_deg(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12],
                                  wall_near, committed, side);
}
"""


@pytest.fixture(scope="module")
def twins():
    from fuzzyspec.codegen.compiler import shared_library

    files = dict(generate_controller(load_hierarchy("builtin:diagnostic_robot")).files)
    files["dr_source.inc"] = files.pop("dr.c")   # compiled once, inside twins.c, so that its statics are reachable
    lib = ctypes.CDLL(str(shared_library(dict(files, **{"twins.c": _TWINS}))))
    D, P = ctypes.c_double, ctypes.POINTER(ctypes.c_double)
    for name, args in [("twin_hypot", [D, D]), ("twin_equipment_bearing_deg", [P, P, ctypes.c_int, D]),
                       ("twin_collision_course_deg", [D]), ("twin_predicted_clearance_m", [P]),
                       ("twin_gap_at", [D, D, D, ctypes.c_int, P]),
                       ("twin_dodge_direction_deg", [P, ctypes.c_int, ctypes.c_int, ctypes.POINTER(ctypes.c_int)])]:
        getattr(lib, name).argtypes, getattr(lib, name).restype = args, D
    return lib


def _array(values):
    return (ctypes.c_double * len(values))(*values)


def test_the_forward_key_reads_round_to_six_digits_as_python_does():
    """_dodge_preference asks round(cos, 6) > 0.05; the C asks cos > T. Same answer at T's neighbours."""
    for threshold, digits in ((0.05, 6), (0.5, 1), (0.125, 3), (1.0, 2), (0.3, 6)):
        t = rounded_above_threshold(threshold, digits)
        x = t
        for _ in range(4):
            x = math.nextafter(x, -math.inf)
        for _ in range(9):
            assert (x > t) == (round(x, digits) > threshold), (threshold, digits, x)
            x = math.nextafter(x, math.inf)


@needs_cc
def test_hypot_is_pythons_to_the_bit(twins):
    """math.hypot is correctly rounded and the C library's is not (glibc differs about once in 500)."""
    rng = __import__("numpy").random.default_rng(3)
    xs = rng.uniform(-3, 3, 100_000) * 10.0 ** rng.uniform(-6, 1, 100_000)
    ys = rng.uniform(-3, 3, 100_000) * 10.0 ** rng.uniform(-6, 1, 100_000)
    pairs = list(zip(xs.tolist(), ys.tolist())) + [(0.0, 0.0), (-0.0, 3.0), (3.0, 4.0), (1e-310, 3e-310), (5e-324, 0.0)]
    # one side 0 (the C returns the other at once): over the whole exponent range, subnormals included
    bits = rng.integers(1, 0x7FF0000000000000, 100_000, dtype=__import__("numpy").int64)
    alone = bits.view(__import__("numpy").float64).tolist()
    pairs += [(a, 0.0) for a in alone[:50_000]] + [(-0.0, -a) for a in alone[50_000:]]
    assert [twins.twin_hypot(x, y) for x, y in pairs] == [math.hypot(x, y) for x, y in pairs]


@needs_cc
def test_the_new_preprocessing_formulas_are_pythons_to_the_bit(twins):
    rng = __import__("numpy").random.default_rng(11)
    for _ in range(3000):   # theta_boundary from 1-4 walls, blended or the paper's nearest
        n = int(rng.integers(1, 5))
        d = rng.uniform(0.0, 2.0, n).round(int(rng.integers(1, 4))).tolist()   # rounded: ties of distance occur
        b = rng.uniform(-math.pi, math.pi, n).tolist()
        for blend in (0.0, 0.15, float(rng.uniform(0.01, 1.0))):
            assert twins.twin_equipment_bearing_deg(_array(d), _array(b), n, blend) == \
                preprocessing.equipment_bearing_deg([(di, math.degrees(bi)) for di, bi in zip(d, b)], blend)
    for trend in rng.uniform(-540.0, 540.0, 2000).tolist() + [-180.0, 0.0, 180.0]:
        assert twins.twin_collision_course_deg(trend) == preprocessing.collision_course_deg(trend)
    # The C takes math.hypot only at the samples that can be the least (tested: the same minimum):
    # random paths, paths that graze a corner, symmetric ones (two samples equal), still ones.
    for k in range(20_000):
        heading, radius = float(rng.choice([0.0, rng.uniform(-4.0, 4.0)])), float(rng.uniform(0.05, 0.3))
        footprint, horizon = (0.429, 0.19), float(rng.choice([10.0, rng.uniform(0.5, 20.0)]))
        apart = rng.uniform(-2.0, 2.0, 2).tolist()
        v = rng.uniform(-0.3, 0.3, 2).tolist()
        if k % 4 == 1:   # toward a point near a footprint corner (in the robot frame), arriving mid-horizon
            corner = [rng.choice([-1, 1]) * 0.2145 + rng.normal(0, 0.02), rng.choice([-1, 1]) * 0.095 + rng.normal(0, 0.02)]
            v = rng.uniform(-0.3, 0.3, 2).tolist()
            apart = [-(corner[0] - v[0] * horizon / 2), -(corner[1] - v[1] * horizon / 2)]
        elif k % 4 == 2:   # straight across the robot's x axis, symmetric about the middle sample
            v, apart = [0.0, 0.2], [-1.0, 0.2 * horizon / 2]
        elif k % 4 == 3:
            v = [0.0, 0.0]
        assert twins.twin_predicted_clearance_m(_array([*apart, *v, heading, radius, *footprint, horizon])) == \
            preprocessing.predicted_clearance_m(tuple(apart), tuple(v), heading, radius, footprint, horizon)


@needs_cc
def test_the_cheap_gap_is_within_its_slack_of_the_exact_one(twins):
    """predicted_clearance_m takes math.hypot only where the cheap root, give or take its slack,
    can be the least: sound only if the slack bounds the difference, everywhere."""
    rng = __import__("numpy").random.default_rng(17)
    slack = ctypes.c_double()
    worst = 0.0
    for _ in range(100_000):
        x0, y0 = (float(v) for v in rng.uniform(-3, 3, 2) * 10.0 ** rng.uniform(-8, 0.5, 2))
        radius = float(rng.uniform(0.0, 0.5))
        exact = twins.twin_gap_at(x0, y0, radius, 1, ctypes.byref(slack))
        cheap = twins.twin_gap_at(x0, y0, radius, 0, ctypes.byref(slack))
        assert abs(cheap - exact) <= slack.value, (x0, y0, radius)
        worst = max(worst, abs(cheap - exact) / slack.value)
    assert worst < 0.01   # room to spare: in theory the slack is ~250 times the worst case; measured, far more


@needs_cc
def test_the_way_out_and_its_side_are_pythons(twins):
    """Every branch of dodge_direction_deg: carry on or stop, a still relative path, the tie and
    its committed side, and each key of the preference (wall near, forward, the fault's side, left)."""
    rng = __import__("numpy").random.default_rng(5)
    side = ctypes.c_int()
    branches: set[tuple[bool, int, bool]] = set()
    deciding: set[int] = set()
    for k in range(20_000):
        heading = float(rng.choice([0.0, math.pi / 2, -math.pi, rng.uniform(-math.pi, math.pi)]))
        obstacle_v = rng.uniform(-0.2, 0.2, 2).tolist()
        intended = [0.1 * math.cos(heading), 0.1 * math.sin(heading)]
        if k % 7 == 0:
            obstacle_v = list(intended)   # standing still relative to the robot if it carries on
        # the robot often within the tie distance of the relative path: a point on it, moved a little
        u = rng.uniform(-0.2, 0.2, 2)
        apart = (rng.uniform(-1.0, 1.0) * u + rng.normal(0, 0.05, 2)).tolist() if k % 2 else rng.uniform(-2, 2, 2).tolist()
        go, stop = (float(rng.choice([rng.uniform(-0.2, 0.3), 0.1, 0.0])) for _ in range(2))
        theta_fault = float(rng.choice([0.0, 1.0, -1.0, rng.uniform(-180.0, 180.0)]))
        theta_boundary = float(rng.uniform(-180.0, 180.0))
        wall_near, committed = bool(rng.integers(0, 2)), [None, 1, -1][k % 3]
        expected = preprocessing.dodge_direction_deg(
            tuple(apart), tuple(obstacle_v), tuple(intended), heading, clearance_go_m=go, clearance_stop_m=stop,
            needed_m=0.1, tie_m=0.1, theta_fault_deg=theta_fault, theta_boundary_deg=theta_boundary,
            wall_near=wall_near, committed=committed)
        got = twins.twin_dodge_direction_deg(
            _array([*apart, *obstacle_v, *intended, heading, go, stop, 0.1, 0.1, theta_fault, theta_boundary]),
            int(wall_near), committed or 0, ctypes.byref(side))
        assert (got, side.value) == expected, k
        branches.add((committed is None, expected[1], go < 0.1))
        if committed is None:   # a tie (either committed side is kept): which key of the preference chose
            kw = dict(clearance_go_m=go, clearance_stop_m=stop, needed_m=0.1, tie_m=0.1, theta_fault_deg=theta_fault,
                      theta_boundary_deg=theta_boundary, wall_near=wall_near)
            ways = {c: preprocessing.dodge_direction_deg(tuple(apart), tuple(obstacle_v), tuple(intended), heading,
                                                         committed=c, **kw)[0] for c in (1, -1)}
            if ways[1] != ways[-1]:
                keys = [preprocessing._dodge_preference(ways[c], theta_fault, theta_boundary, wall_near) for c in (1, -1)]
                deciding.add(next(i for i in range(4) if keys[0][i] != keys[1][i]))
    assert len(branches) == 8   # both sides, with and without a committed one, carrying on and not
    assert deciding == {0, 1, 2, 3}   # ties decided by each key: away from the wall, forward, fault side, left
