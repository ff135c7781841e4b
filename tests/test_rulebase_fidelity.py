"""Fidelity of rulebases/*.yaml to the paper's Tables 1-9 and Section 3.2.

The expected cells come from tests/paper_tables.py (transcribed from the paper, not from
the rule files). Every rule file is evaluated at the crisp centre (the term's peak) of
every row and column set, and the output is compared with the value of the level the
paper's cell names, looked up in the loaded file's ``constants``. Mamdani tables are
compared with the centroid of the expected output set, computed here.
"""

from __future__ import annotations

import itertools
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import fuzzyspec
import paper_tables as T

RULEBASES = Path(__file__).resolve().parent.parent / "rulebases"
SIGNALS = [(40.0, 60.0), (40.0, -60.0), (-40.0, 60.0), (-40.0, -60.0)]  # (theta_fault, theta_boundary), none on a tie
TOL = 1e-9
# Not one of the paper's tables: the hierarchy, and the equipment-protection stage (issue 10,
# our design; several partitions over one input by design, tested on its own below).
NOT_PAPER = {"diagnostic_robot", "diagnostic_robot_tuned", "equipment_protection"}
# A second partition over one input, by design: navigation's Approach/Open pair on
# d_boundary (issue 10, the table "Arrival": where Table 1's rows M and S give way to the
# square approach). Each partition is checked on its own.
SECOND_PARTITIONS = {("navigation", "d_boundary"): ("Approach", "Open")}


def partitions(fis, name):
    """The label groups of one input that each form a partition."""
    labels = list(fis.spec.inputs[name].terms)
    second = SECOND_PARTITIONS.get((fis.name, name), ())
    groups = [[k for k in labels if k not in second], list(second)]
    return [g for g in groups if g]


@pytest.fixture(scope="module")
def systems():
    return {p.stem: fuzzyspec.load(p) for p in sorted(RULEBASES.glob("*.yaml")) if p.stem not in NOT_PAPER}


def centre(fis, name, label):
    return float(fis.spec.inputs[name].terms[label].peak())


def level(fis, cell: str, theta_fault: float, theta_boundary: float, enhanced: bool = False) -> float:
    """The numeric value of a paper cell in this file (E level: the level named <name>E)."""
    c = fis.constants
    suffix = "E" if enhanced else ""
    if cell == "0":
        return 0.0
    m = re.fullmatch(r"sgn\(fault\)\*(L\d)", cell)
    if m:
        return math.copysign(1.0, theta_fault) * c[m.group(1) + suffix]
    m = re.fullmatch(r"-sgn\(boundary\)\*(L\d)", cell)
    if m:
        return -math.copysign(1.0, theta_boundary) * c[m.group(1) + suffix]
    m = re.fullmatch(r"([+-]?)([LPN]\d)", cell)
    assert m, f"unreadable cell {cell!r}"
    return (-1.0 if m.group(1) == "-" else 1.0) * c[m.group(2) + suffix]


def check(fis, output, points, expected, where):
    """Evaluate all points at once; fail listing every cell that differs."""
    names = points[0].keys()
    batch = {k: np.array([p[k] for p in points], dtype=float) for k in names}
    got = np.asarray(fis.evaluate(batch)[output])
    want = np.array(expected)
    bad = np.nonzero(~np.isclose(got, want, atol=1e-6, rtol=0))[0]
    assert bad.size == 0, f"{fis.name}.{output}: {bad.size} of {len(points)} cells differ:\n" + "\n".join(
        f"  {where[i]}: got {got[i]:.6g}, expected {want[i]:.6g}" for i in bad[:25]
    )


# ---------------------------------------------------------------------------------------
# Partitions: at a term's peak only that term is active, so the tests below read one cell
# ---------------------------------------------------------------------------------------
def test_every_term_peak_is_exclusive(systems):
    for fis in systems.values():
        for name in fis.spec.inputs:
            for labels in partitions(fis, name):
                if len(labels) < 2:
                    continue
                for label in labels:
                    x = np.array([centre(fis, name, label)])
                    mu = {k: float(v[0]) for k, v in fis.memberships(name, x).items() if k in labels}
                    assert mu[label] == pytest.approx(1.0), (fis.name, name, label, mu)
                    others = {k: v for k, v in mu.items() if k != label and v > 0}
                    assert not others, f"{fis.name}.{name}: at the peak of {label} ({x[0]:g}) also {others}"


def test_partitions_sum_to_one(systems):
    """Ruspini partitions (neighbours add up to 1), except the documented 1-degree tie band
    (-180, -179) of HN on the seven-set angle inputs, where only HN is (partly) true."""
    for fis in systems.values():
        for name, spec in fis.spec.inputs.items():
            for labels in partitions(fis, name):
                if len(labels) < 2:
                    continue
                lo, hi = spec.range.min, spec.range.max
                x = np.linspace(lo, hi, 7201)
                total = sum(v for k, v in fis.memberships(name, x).items() if k in labels)
                keep = np.ones_like(x, dtype=bool)
                if "HN" in labels:
                    keep &= ~((x > -180) & (x < -179))
                    band = (x > -180) & (x < -179)
                    assert np.all(total[band] > 0), f"{fis.name}.{name}: nothing true in the tie band"
                assert np.allclose(total[keep], 1.0), f"{fis.name}.{name} {labels}: memberships do not sum to 1"


def test_labels_sit_where_the_paper_puts_them(systems):
    nav, stat, dyn = systems["navigation"], systems["static_avoidance"], systems["dynamic_avoidance"]
    for fis, name in ((nav, "theta_fault"), (stat, "theta_obs")):
        peaks = {label: centre(fis, name, label) for label in T.THETA7}
        assert peaks["Z"] == 0
        for label, side in T.THETA7_SIDE.items():
            assert np.sign(peaks[label]) == side, (name, label, peaks[label])
        assert 0 < peaks["SP"] < peaks["MP"] < peaks["HP"] and 0 > peaks["SN"] > peaks["MN"] > peaks["HN"]
        mu = fis.memberships(name, np.array([90.0, 180.0, -90.0, -157.5]))
        assert mu["HP"][0] == 1 and mu["HP"][1] == 1, "HP must cover L..B (90..180)"
        assert mu["HN"][2] == 1 and mu["HN"][3] == 1, "HN must cover R..BSR (-90..-157.5)"
    # dynamic_avoidance's one angle input (issue 10: the way out, theta_dodge) keeps the
    # paper's eight 45-degree sectors
    for label, angle in T.SECTOR_ANGLE.items():
        mu = dyn.memberships("theta_dodge", np.array([angle]))
        assert mu[label][0] == 1, label
    # the back sector, written around +180, covers -180 too (its shifted copy)
    assert dyn.memberships("theta_dodge", np.array([-180.0]))["B"][0] == 1
    for fis in (nav, stat):
        p = [centre(fis, "d_boundary", label) for label in ("VN", "N", "M", "F")]
        assert p == sorted(p) and len(set(p)) == 4
    for fis in (nav, stat):
        p = [centre(fis, "delta_theta", label) for label in ("S", "M", "L")]
        assert p == sorted(p) and len(set(p)) == 3
        assert fis.memberships("delta_theta", np.array([90.0, 180.0]))["L"].tolist() == [1.0, 1.0], \
            "delta_theta > 90 means the fault is not on the nearest equipment: L"
    for key in ("static_avoidance", "dynamic_avoidance", "necessity", "urgency"):
        fis = systems[key]
        mu = fis.memberships("breached", np.array([0.95, 1.0, 1.5]))
        assert mu["S"][0] == 0 and mu["S"][1] == 0, "S only when L > 1 (paper Section 4.1.1)"
        assert mu["S"][2] == 1
        assert centre(fis, "breached", "E") < centre(fis, "breached", "PC") < 1.0
    for key in ("necessity", "urgency"):
        fis = systems[key]
        mu = fis.memberships("trend", np.array([180.0, -180.0, 0.0]))
        assert mu["Approach"].tolist() == [1.0, 1.0, 0.0] and mu["Recede"].tolist() == [0.0, 0.0, 1.0]
    nec = systems["necessity"]
    mu = nec.memberships("block", np.array([0.0, 45.0, -45.0, 180.0]))
    assert mu["Block"][0] == 1 and mu["NoBlock"][3] == 1
    assert mu["Block"][1] == pytest.approx(0.5) and mu["NoBlock"][1] == pytest.approx(0.5), "cross at 45 deg"
    assert mu["Block"][2] == pytest.approx(0.5) and mu["NoBlock"][2] == pytest.approx(0.5), "cross at -45 deg"


def test_shared_inputs_use_the_same_sets(systems):
    """The paper reuses membership functions: breached (static = dynamic = switching),
    theta_sta_obs = theta_fault partition, theta_obs_v = theta_dyn_obs sectors, trend."""

    def sets(key, name):
        return {k: t.text() for k, t in systems[key].spec.inputs[name].terms.items()}

    assert sets("navigation", "theta_fault") == sets("static_avoidance", "theta_obs")
    for key in ("dynamic_avoidance", "necessity", "urgency"):
        assert sets(key, "breached") == sets("static_avoidance", "breached"), key
    assert sets("static_avoidance", "d_boundary") == {k: v for k, v in sets("navigation", "d_boundary").items()
                                                      if k in ("VN", "N", "M", "F")}
    assert sets("static_avoidance", "delta_theta") == sets("navigation", "delta_theta")
    assert sets("necessity", "trend") == sets("urgency", "trend")


# ---------------------------------------------------------------------------------------
# Output levels
# ---------------------------------------------------------------------------------------
LOCK_DEG = math.degrees(math.atan(0.25 / 0.5))


def test_levels_are_ordered_and_physical(systems):
    nav = systems["navigation"].constants
    steer = [nav[f"L{k}"] for k in range(1, 7)]
    assert 0 < steer[0] and all(a < b for a, b in zip(steer, steer[1:])) and steer[-1] <= LOCK_DEG
    forward = [nav[f"P{k}"] for k in range(1, 7)]
    assert 0 < forward[0] and all(a < b for a, b in zip(forward, forward[1:]))
    assert forward[-1] == pytest.approx(0.10, rel=0.05), "P6 cruises at the desired 0.1 m/s (contract)"
    brake = [nav[f"N{k}"] for k in range(1, 5)]
    assert brake[0] < 0 and all(a > b for a, b in zip(brake, brake[1:])), "N1..N4: braking, growing"
    c = systems["static_avoidance"].constants
    for k in (1, 2, 3):
        assert 0 < c[f"L{k}"] < c[f"L{k}E"] <= LOCK_DEG, k                # E: more steering
    assert c["L1"] < c["L2"] < c["L3"]
    for k in range(1, 6):
        assert 0 < c[f"P{k}E"] < c[f"P{k}"], k                            # E: less forward traction
    assert c["N1E"] < c["N1"] < 0                                        # E: more braking
    assert all(c[f"P{k}"] < c[f"P{k + 1}"] for k in range(1, 5))
    d = systems["dynamic_avoidance"].constants                            # issue 10: the dodge tables
    for k in (2, 3):
        assert 0 < d[f"L{k}"] < d[f"L{k}E"] <= LOCK_DEG, k
    assert d["L2"] < d["L3"] and d["NBE"] < d["NB"] < 0                   # E: more steering, harder braking
    for c in (systems["static_avoidance"].constants, d):
        for k in range(1, 7):  # a traction level means the same speed in every controller (P6: issue 10, the dodge at full speed)
            if f"P{k}" in c:
                assert c[f"P{k}"] == nav[f"P{k}"], k
        if "N1" in c:
            assert c["N1"] == nav["N1"]


def test_every_constant_has_a_unit_and_a_note():
    for path in sorted(RULEBASES.glob("*.yaml")):
        data = yaml.safe_load(path.read_text())
        for name, c in (data.get("constants") or {}).items():
            assert "unit" in c and c.get("note"), f"{path.name}: constant {name} lacks unit or note"


# ---------------------------------------------------------------------------------------
# Tables 1 and 2: navigation
# ---------------------------------------------------------------------------------------
FRONT_HALF = ("Z", "SP", "SN", "MP", "MN")   # Table 1 columns kept as the paper's (issue 10: HP/HN below)


def test_table1_navigation_steering(systems):
    """Table 1 as the paper's: the row L everywhere; the rows M and S (the fault on the
    nearest equipment) beyond D_AWAY from the protection boundary, where the square
    approach (table "Arrival", tested below) has handed back to it. Departure, issue 10."""
    fis = systems["navigation"]
    away = fis.constants["D_AWAY"]
    points, expected, where = [], [], []
    for dt, row in T.TABLE1.items():
        distances = [centre(fis, "d_boundary", d) for d in T.D_BOUNDARY] if dt == "L" else [away, 3.0]
        for col in FRONT_HALF:
            for d, tb in itertools.product(distances, (0.0, 90.0, -90.0, 180.0)):
                # there, Table 1 depends on neither d_boundary nor where the equipment is
                points.append({"theta_fault": centre(fis, "theta_fault", col),
                               "delta_theta": centre(fis, "delta_theta", dt),
                               "d_boundary": d, "theta_boundary": tb, "steering_prev": 0.0, "give_way": 0.0})
                expected.append(level(fis, row[col], 1.0, 1.0))
                where.append(f"delta_theta={dt}, theta_fault={col}, d_boundary={d}, theta_boundary={tb:g}")
    check(fis, "steering", points, expected, where)


def test_arrival_steers_for_the_square_approach_near_the_faults_wall(systems):
    """Departure (issue 10, arrive): within D_APPROACH of the protection boundary, with the fault
    on the nearest equipment (delta_theta S or M), the steering drives the heading toward twice
    the fault's angle off the wall's normal: K * wrap(2 theta_fault - theta_boundary), within the
    L6 lock; 0 when the robot faces the wall with the fault dead ahead."""
    fis = systems["navigation"]
    c = fis.constants
    points, expected, where = [], [], []
    for dt in ("S", "M"):
        beta = centre(fis, "delta_theta", dt)
        for col, sign, d in itertools.product(FRONT_HALF, (1.0, -1.0), (0.0, 0.3, c["D_APPROACH"])):
            tf = centre(fis, "theta_fault", col)
            tb = tf - sign * beta              # the wall's normal, beta off the fault
            points.append({"theta_fault": tf, "delta_theta": beta, "d_boundary": d, "theta_boundary": tb,
                           "steering_prev": 0.0, "give_way": 0.0})
            e = (2 * tf - tb + 180.0) % 360.0 - 180.0
            expected.append(max(-c["L6"], min(c["L6"], c["K_ARRIVE"] * e)))
            where.append(f"delta_theta={dt}, theta_fault={col}, theta_boundary={tb:g}, d_boundary={d}")
    check(fis, "steering", points, expected, where)
    square = fis.evaluate({"theta_fault": 0.0, "delta_theta": 0.0, "d_boundary": 0.2, "theta_boundary": 0.0,
                           "steering_prev": 0.0, "give_way": 0.0})
    assert square["steering"] == pytest.approx(0.0)


def test_table2_navigation_traction(systems):
    fis = systems["navigation"]
    points, expected, where = [], [], []
    covered = set()
    for ds, dts, row in T.TABLE2:
        for d, dt in itertools.product(ds, dts):
            covered.add((d, dt))
            if (d, dt) == ("VN", "M"):
                continue   # departure (issue 10), tested below
            for col, cell in row.items():
                points.append({"theta_fault": centre(fis, "theta_fault", col),
                               "delta_theta": centre(fis, "delta_theta", dt),
                               "d_boundary": centre(fis, "d_boundary", d), "theta_boundary": 90.0,
                               "steering_prev": 0.0, "give_way": 0.0})
                expected.append(level(fis, cell, 1.0, 1.0))
                where.append(f"d_boundary={d}, delta_theta={dt}, theta_fault={col}")
    assert covered == set(itertools.product(T.D_BOUNDARY, T.DELTA))
    check(fis, "traction", points, expected, where)


def test_table2_on_the_boundary_with_the_fault_to_one_side_creeps_on(systems):
    """Departure (issue 10): the paper brakes on the boundary when delta_theta is M (the fault
    on this equipment, to one side); that stopped robots 30-40 cm short of faults they were
    approaching at an angle. It creeps on at P1; the equipment-protection stage stops it where
    it would advance toward the equipment."""
    fis = systems["navigation"]
    for col in T.THETA7:
        out = fis.evaluate({"theta_fault": centre(fis, "theta_fault", col), "delta_theta": centre(fis, "delta_theta", "M"),
                            "d_boundary": 0.0, "theta_boundary": 90.0, "steering_prev": 0.0, "give_way": 0.0})
        assert out["traction"] == pytest.approx(fis.constants["P1"])


def fault_behind(fis, theta_fault, theta_boundary, d_boundary, steering_prev=0.0):
    return fis.evaluate({"theta_fault": theta_fault, "delta_theta": abs((theta_fault - theta_boundary + 180) % 360 - 180),
                         "d_boundary": d_boundary, "theta_boundary": theta_boundary,
                         "steering_prev": steering_prev, "give_way": 0.0})["steering"]


def test_navigation_fault_behind_turns_at_full_lock(systems):
    """Departure (issue 10, failure mode 3): a fault behind is turned to at L6 (the paper: L3,
    L5 or L6 by delta_theta), toward it when no equipment is within reach of the turn."""
    fis = systems["navigation"]
    l6 = fis.constants["L6"]
    for behind in (100.0, 135.0, 170.0, 180.0):
        assert fault_behind(fis, behind, 90.0, 3.0) == pytest.approx(l6)          # equipment beyond reach
        assert fault_behind(fis, -behind if behind != 180.0 else -179.0, 90.0, 3.0) == pytest.approx(-l6)


def test_navigation_fault_behind_turns_away_from_equipment_within_reach(systems):
    """Well behind (|theta_fault| >= 105; 120 before the sixth round) and with the equipment
    within a full-lock turn's reach, the turn goes away from the equipment; the two
    preferences never average to no turn."""
    fis = systems["navigation"]
    l6 = fis.constants["L6"]
    assert fault_behind(fis, 150.0, 90.0, 0.5) == pytest.approx(-l6)    # fault behind-left, wall on the left: right
    assert fault_behind(fis, -150.0, -90.0, 0.5) == pytest.approx(l6)   # mirrored
    assert fault_behind(fis, 150.0, -90.0, 0.5) == pytest.approx(l6)    # wall on the right: left, toward the fault
    assert fault_behind(fis, 95.0, 90.0, 0.5) == pytest.approx(l6)      # fault abeam: toward it
    # 10 deg past abeam with its wall in reach: away from the wall (the turn toward the fault
    # sweeps into it: navigation-1700-0034 met that wall at 45 deg and stopped)
    assert fault_behind(fis, 100.0, 90.0, 0.5) == pytest.approx(-l6)
    assert fault_behind(fis, -100.0, -90.0, 0.5) == pytest.approx(l6)
    # across the whole blend (distance and angle) the steering is a full-lock turn, never less
    for tf in np.linspace(95, 180, 18):
        for d in np.linspace(0.5, 1.5, 11):
            for tb in (60.0, 90.0, 120.0, -60.0, -90.0):
                for prev in (-l6, 0.0, 7.0, l6):
                    assert abs(fault_behind(fis, float(tf), tb, float(d), prev)) == pytest.approx(l6)


def test_navigation_fault_behind_keeps_the_turn_under_way_where_the_preferences_balance(systems):
    """Departure (issue 10, fifth round): where "toward the fault" and "away from the wall in
    reach" balance (the reach blend) the turn already under way (steering_prev) keeps its side,
    instead of the sign flipping with every few centimetres (a sliding mode that drove robots
    straight out of the cell); a clear preference still wins whatever the turn under way."""
    fis = systems["navigation"]
    c = fis.constants
    l6 = c["L6"]
    # fault 150 deg right-behind, wall on the right: toward the fault is right, away from the wall left
    balance = c["D_OPEN"] - (c["D_OPEN"] - c["D_REACH"]) / 2     # the two weigh the same here
    assert fault_behind(fis, -150.0, -90.0, balance, +l6) == pytest.approx(l6)
    assert fault_behind(fis, -150.0, -90.0, balance, -l6) == pytest.approx(-l6)
    for d in (balance - 0.03, balance + 0.03):                  # a few centimetres either way: kept
        assert fault_behind(fis, -150.0, -90.0, d, +l6) == pytest.approx(l6)
        assert fault_behind(fis, -150.0, -90.0, d, -l6) == pytest.approx(-l6)
    assert fault_behind(fis, -150.0, -90.0, c["D_REACH"] - 0.2, -l6) == pytest.approx(l6)   # wall in reach: away
    assert fault_behind(fis, -150.0, -90.0, c["D_OPEN"] + 0.5, +l6) == pytest.approx(-l6)   # beyond reach: toward the fault


# ---------------------------------------------------------------------------------------
# Tables 3 and 4: static avoidance (S, PC, E levels)
# ---------------------------------------------------------------------------------------
def _paper_pass_sides(d, col, tf, tb):
    """Departure (issue 10): the sign of the Z, SP and SN cells is the controller's pass_side
    (scenarios/preprocessing.py static_pass_side). The paper's cell is what the file gives
    when pass_side is the paper's sign for that cell: Z sgn(theta_fault) in rows F/M,
    -sgn(theta_boundary) in N/VN; SP -1, SN +1 (away from the obstacle). The other columns
    do not read it: both signs."""
    if col == "Z":
        return [math.copysign(1.0, tf) if d in ("F", "M") else -math.copysign(1.0, tb)]
    return {"SP": [-1.0], "SN": [1.0]}.get(col, [1.0, -1.0])


BESIDE = {"MP": 1.0, "HP": 1.0, "MN": -1.0, "HN": -1.0}   # the obstacle's side in the beside columns


def _beside_steering(fis, d, col, theta_fault, enhanced, turn_clear):
    """Departure (issue 10, the stalls of this session): with the obstacle beside (MP, MN,
    HP, HN) static avoidance steers toward the fault, at most L3, and never toward the
    obstacle's side; far from equipment (F, M) MP and MN still turn away by at least the
    paper's L1 (MP -L1, MN +L1). With the obstacle abeam or behind (HP, HN) and a full-lock
    turn toward its side clear of it (turn_clearance Clear), toward the fault on either side."""
    c, e = fis.constants, "E" if enhanced else ""
    obstacle_side = BESIDE[col]
    toward_fault = max(-c["L3" + e], min(c["L3" + e], c["K_SEEK"] * theta_fault))
    if turn_clear and col in ("HP", "HN"):
        return toward_fault
    away = -obstacle_side * c["L1" + e] if col in ("MP", "MN") and d in ("F", "M") else 0.0
    # the bound on the obstacle's side: `away` (-L1 / +L1) or straight ahead (0)
    return min(toward_fault, away) if obstacle_side > 0 else max(toward_fault, away)


def _static_points(fis, breached_label, cell_of, output):
    points, expected, where = [], [], []
    for d, dt, col, (tf, tb), turn in itertools.product(T.D_BOUNDARY, T.DELTA, T.THETA7, SIGNALS, ("Blocked", "Clear")):
        cell, enhanced = cell_of(d, dt, col)
        for side in _paper_pass_sides(d, col, tf, tb):
            points.append({"breached": centre(fis, "breached", breached_label),
                           "theta_obs": centre(fis, "theta_obs", col),
                           "d_boundary": centre(fis, "d_boundary", d),
                           "delta_theta": centre(fis, "delta_theta", dt),
                           "theta_fault": tf,
                           "pass_side": side,
                           "turn_clearance": centre(fis, "turn_clearance", turn), "give_way": 0.0})
            if output == "steering" and col in BESIDE and breached_label != "S":
                expected.append(_beside_steering(fis, d, col, tf, enhanced, turn == "Clear"))
            else:
                expected.append(level(fis, cell, tf, tb, enhanced))
            where.append(f"breached={breached_label}, d_boundary={d}, delta_theta={dt}, theta_obs={col}, "
                         f"theta_fault={tf:g}, theta_boundary={tb:g}, pass_side={side:g}, turn_clearance={turn}")
    check(fis, output, points, expected, where)


def test_static_giving_way_brakes_and_leaves_the_steering_alone(systems):
    """Departure (issue 10, sixth round): with give_way 1 (a moving obstacle to let by) the
    traction is N_GIVE whatever else holds, the steering what it is without it; with give_way
    0 the rule adds nothing (the paper's cells, checked above, hold exactly)."""
    fis = systems["static_avoidance"]
    grid = list(itertools.product(("E", "PC", "S"), T.D_BOUNDARY, T.DELTA, T.THETA7, (-60.0, 60.0), (1.0, -1.0), (0.0, 0.5)))
    def at(give_way):
        columns = list(zip(*grid))
        return fis.evaluate({"breached": np.array([centre(fis, "breached", b) for b in columns[0]]),
                             "d_boundary": np.array([centre(fis, "d_boundary", d) for d in columns[1]]),
                             "delta_theta": np.array([centre(fis, "delta_theta", dt) for dt in columns[2]]),
                             "theta_obs": np.array([centre(fis, "theta_obs", c) for c in columns[3]]),
                             "theta_fault": np.array(columns[4]), "pass_side": np.array(columns[5]),
                             "turn_clearance": np.array(columns[6]), "give_way": np.full(len(grid), give_way)})
    off, on = at(0.0), at(1.0)
    assert np.all(on["traction"] == fis.constants["N_GIVE"]) and fis.constants["N_GIVE"] < 0
    np.testing.assert_array_equal(on["steering"], off["steering"])
    assert np.all(off["traction"] > fis.constants["N_GIVE"])          # no cell brakes that hard without it


def test_navigation_giving_way_brakes_and_leaves_the_steering_alone(systems):
    """Departure (issue 10, eighth round): navigation gives way as static avoidance does. With
    give_way 1 the traction is N_GIVE (static avoidance's brake) wherever the robot is and
    whatever it steers, the steering what it is without it; with give_way 0 Table 2 alone
    (its cells are checked above)."""
    fis = systems["navigation"]
    grid = list(itertools.product(np.linspace(-180.0, 180.0, 25), np.linspace(0.0, 180.0, 7),
                                  (0.0, 0.05, 0.3, 0.7, 2.0), np.linspace(-180.0, 180.0, 9), (-26.5, 0.0, 26.5)))
    columns = [np.array(c) for c in zip(*grid)]
    def at(give_way):
        return fis.evaluate({"theta_fault": columns[0], "delta_theta": columns[1], "d_boundary": columns[2],
                             "theta_boundary": columns[3], "steering_prev": columns[4],
                             "give_way": np.full(len(grid), give_way)})
    off, on = at(0.0), at(1.0)
    assert fis.constants["N_GIVE"] == systems["static_avoidance"].constants["N_GIVE"] < 0
    assert np.all(on["traction"] == fis.constants["N_GIVE"])
    np.testing.assert_array_equal(on["steering"], off["steering"])
    assert np.mean(off["traction"] > fis.constants["N_GIVE"]) > 0.9   # without it the robot mostly drives on


@pytest.mark.parametrize("breached", ["PC", "E"])
def test_static_crossing_an_obstacles_front_turns_at_l3(systems, breached):
    """Departure (issue 10): passing an SP/SN obstacle on the side of its bearing (pass_side
    chosen so by a wall that closes the other side) takes the hardest avoidance turn, L3."""
    fis = systems["static_avoidance"]
    e = "E" if breached == "E" else ""
    for col, side in (("SP", 1.0), ("SN", -1.0)):
        for d in T.D_BOUNDARY:
            out = fis.evaluate({"breached": centre(fis, "breached", breached), "theta_obs": centre(fis, "theta_obs", col),
                                "d_boundary": centre(fis, "d_boundary", d), "delta_theta": 90.0, "pass_side": side,
                                "theta_fault": 90.0, "turn_clearance": 0.0, "give_way": 0.0})
            assert out["steering"] == pytest.approx(side * fis.constants["L3" + e]), (col, d)


def _table3_cell(d, col):
    for ds, row in T.TABLE3:
        if d in ds:
            return row[col]
    raise AssertionError(d)


def _table4_cell(d, dt, col):
    for ds, dts, row in T.TABLE4:
        if d in ds and dt in dts:
            return row[col]
    raise AssertionError((d, dt))


@pytest.mark.parametrize("breached", ["PC", "E"])
def test_table3_static_steering(systems, breached):
    fis = systems["static_avoidance"]
    _static_points(fis, breached, lambda d, dt, col: (_table3_cell(d, col), breached == "E"), "steering")


@pytest.mark.parametrize("breached", ["PC", "E"])
def test_table4_static_traction(systems, breached):
    fis = systems["static_avoidance"]
    _static_points(fis, breached, lambda d, dt, col: (_table4_cell(d, dt, col), breached == "E"), "traction")


def test_static_s_level(systems):
    fis = systems["static_avoidance"]
    _static_points(fis, "S", lambda d, dt, col: (T.TABLE3_S_LEVEL, False), "steering")
    _static_points(fis, "S", lambda d, dt, col: (T.TABLE4_S_LEVEL, False), "traction")


# ---------------------------------------------------------------------------------------
# Tables 5, 6, 7: dynamic avoidance
# ---------------------------------------------------------------------------------------
def test_table5_6_tables_cover_every_sector():
    assert sorted(o for rows, _ in T.TABLE5 for o in rows) == sorted(T.SECTOR_ANGLE)
    assert sorted(v for vels in T.TABLE6 for v in vels) == sorted(T.SECTORS)
    assert all(len(cells) == 8 for _, cells in T.TABLE5)


DODGE_SIDE = {"F": 0, "FL": 1, "L": 1, "BL": 1, "B": 0, "BR": -1, "R": -1, "FR": -1}


@pytest.mark.parametrize("breached", ["PC", "E"])
def test_dynamic_avoidance_steers_toward_the_way_out(systems, breached):
    """Issue 10 (replacing Tables 5 and 6): turn toward theta_dodge, the way out of the
    obstacle's relative path; none straight ahead or behind (speed does it there)."""
    fis = systems["dynamic_avoidance"]
    c, e = fis.constants, "E" if breached == "E" else ""
    for label, angle in T.SECTOR_ANGLE.items():
        out = fis.evaluate({"breached": centre(fis, "breached", breached), "theta_dodge": angle})["steering"]
        side = DODGE_SIDE[label]
        if side == 0:
            assert out == pytest.approx(0.0), label
        else:
            assert math.copysign(1.0, out) == side and abs(out) >= c["L2" + e] - TOL, (label, out)
    assert abs(fis.evaluate({"breached": centre(fis, "breached", breached), "theta_dodge": 90.0})["steering"]) == \
        pytest.approx(c["L3" + e])


@pytest.mark.parametrize("breached", ["PC", "E"])
def test_dynamic_avoidance_brakes_only_when_the_way_out_is_behind(systems, breached):
    """Issue 10 (replacing Table 7): keep moving when the way out is ahead or beside (turning
    needs speed; slowing in front of an obstacle's path holds the robot in it), brake when
    it is behind (let the obstacle pass); the E level brakes harder, never moves slower."""
    fis = systems["dynamic_avoidance"]
    c = fis.constants
    for label, angle in T.SECTOR_ANGLE.items():
        out = fis.evaluate({"breached": centre(fis, "breached", breached), "theta_dodge": angle})["traction"]
        if label in ("B", "BL", "BR"):
            assert out == pytest.approx(c["NBE" if breached == "E" else "NB"]), label
        else:
            assert out >= c["P2"] - TOL, (label, out)


def test_dynamic_s_level(systems):
    """Paper Section 4.2.2: S level, no steering and P5, whatever the way out; departure
    (issue 10): where the way out is behind (BL, B, BR: let it pass) the S level brakes at NB
    as the PC level does, so that its P5 cannot outvote the brake near the safety boundary."""
    fis = systems["dynamic_avoidance"]
    angles = np.array(list(T.SECTOR_ANGLE.values()))
    out = fis.evaluate({"breached": np.full_like(angles, centre(fis, "breached", "S")), "theta_dodge": angles})
    assert np.allclose(out["steering"], 0.0)
    behind = np.isin(list(T.SECTOR_ANGLE), ["BL", "B", "BR"])
    assert np.allclose(out["traction"][~behind], fis.constants["P5"])
    assert np.allclose(out["traction"][behind], fis.constants["NB"])
    # between S and PC (breached 1.0-1.35) a way out behind is never a push forward
    blend = fis.evaluate({"breached": np.linspace(0.9, 1.5, 13), "theta_dodge": np.full(13, 180.0)})["traction"]
    assert np.all(blend <= fis.constants["NB"] + TOL), blend


def test_an_obstacle_dead_ahead_is_avoided_at_l3_on_the_side_chosen(systems):
    """An obstacle dead ahead is always avoided at L3, on pass_side, near equipment or far.
    The side, ties included (the paper's left in its head-on case), is settled before the
    rule file: scenarios/preprocessing.py static_pass_side and dodge_direction_deg
    (tests/test_preprocessing.py)."""
    stat = systems["static_avoidance"]
    base = {"breached": centre(stat, "breached", "PC"), "theta_obs": 0.0, "delta_theta": 90.0}
    for d, side, fault, turn in itertools.product((1.0, 0.0), (1.0, -1.0), (-90.0, 0.0, 90.0), (0.0, 0.5)):
        assert stat.evaluate(dict(base, d_boundary=d, pass_side=side, theta_fault=fault,   # whatever the fault
                                  turn_clearance=turn, give_way=0.0))["steering"] == \
            pytest.approx(side * stat.constants["L3"])


# ---------------------------------------------------------------------------------------
# Tables 8 and 9: Mamdani
# ---------------------------------------------------------------------------------------
def single_set_centroid(fis, output, label):
    spec = fis.spec.outputs[output]
    y = np.linspace(spec.range.min, spec.range.max, 20001)
    mu = fis.memberships(output, y)[label]
    return float(np.sum(y * mu) / np.sum(mu))


def _labels(fis, name, label):
    return list(fis.spec.inputs[name].terms) if label == "any" else [label]


def test_table8_necessity(systems):
    fis = systems["necessity"]
    points, expected, where = [], [], []
    for breached, trend, block, out in T.TABLE8:
        for tr, bl in itertools.product(_labels(fis, "trend", trend), _labels(fis, "block", block)):
            points.append({"breached": centre(fis, "breached", breached), "trend": centre(fis, "trend", tr),
                           "block": centre(fis, "block", bl)})
            expected.append(single_set_centroid(fis, "necessity", out))
            where.append(f"breached={breached}, trend={tr}, block={bl} -> {out}")
    assert len(points) == 12
    names = points[0].keys()
    got = fis.evaluate({k: np.array([p[k] for p in points]) for k in names})["necessity"]
    bad = [f"{w}: got {g:.4f}, expected {e:.4f}" for w, g, e in zip(where, got, expected) if abs(g - e) > 2e-3]
    assert not bad, "\n".join(bad)


def test_table9_urgency(systems):
    fis = systems["urgency"]
    rows = [(b, tr, out) for b, trend, out in T.TABLE9 for tr in _labels(fis, "trend", trend)]
    assert len(rows) == 6
    got = fis.evaluate({"breached": np.array([centre(fis, "breached", b) for b, _, _ in rows]),
                        "trend": np.array([centre(fis, "trend", tr) for _, tr, _ in rows])})["urgency"]
    for (b, tr, out), g in zip(rows, got):
        assert g == pytest.approx(single_set_centroid(fis, "urgency", out), abs=2e-3), (b, tr, out)


def test_mamdani_output_sets_are_ordered_and_split_by_t_avoid(systems):
    nec = [single_set_centroid(systems["necessity"], "necessity", k) for k in T.NECESSITY_ORDER]
    assert all(a < b for a, b in zip(nec, nec[1:]))
    assert nec[1] < T.T_AVOID < nec[2], "Med must stay below T_avoid and High above it"
    urg = [single_set_centroid(systems["urgency"], "urgency", k) for k in T.URGENCY_ORDER]
    assert all(a < b for a, b in zip(urg, urg[1:]))
    for key, out in (("necessity", "necessity"), ("urgency", "urgency")):
        spec = systems[key].spec.outputs[out]
        assert (spec.range.min, spec.range.max) == (0, 1)
        assert spec.defuzzifier.method == "centroid"


# ---------------------------------------------------------------------------------------
# Section 3.2: fault azimuth
# ---------------------------------------------------------------------------------------
def mic_angles():
    return np.array([T.MIC_SPACING_DEG * j for j in range(16)])


def intensities(source_deg, field):
    """Normalised intensities I_j = S_j / S_max for a source at ``source_deg``."""
    off = np.radians(mic_angles() - source_deg)
    if field == "cardioid":
        s = (1 + np.cos(off)) / 2
    elif field == "narrow":          # a sharp, non-polynomial beam: Gaussian, sigma 25 deg
        s = np.exp(-((np.degrees(np.angle(np.exp(1j * off)))) ** 2) / (2 * 25.0 ** 2))
    else:
        raise ValueError(field)
    return {f"I_{m}": v for m, v in zip(T.MICROPHONES, s / s.max())}


def angle_error(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def test_microphone_axes_match_the_paper(systems):
    fis = systems["fault_azimuth"]
    for j, m in enumerate(T.MICROPHONES):
        # one microphone hears the source alone: the estimate is its axis
        values = {f"I_{k}": (1.0 if k == m else 0.0) for k in T.MICROPHONES}
        got = fis.evaluate(values)["theta_fault"]
        assert angle_error(got, T.MIC_SPACING_DEG * j) < 1e-9, (m, got)


def test_source_behind_circular_right_literal_wrong(systems):
    circ, lit = systems["fault_azimuth"], systems["fault_azimuth_literal"]
    for field in ("cardioid", "narrow"):
        values = intensities(180.0, field)
        assert angle_error(circ.evaluate(values)["theta_fault"], 180.0) < 0.5, field
        literal = lit.evaluate(values)["theta_fault"]
        # the arithmetic mean pairs +157.5 with -157.5 (and so on) and is left with
        # 180 * w_B / sum(w): about +30 deg for the cardioid, +91 for the narrow beam
        assert angle_error(literal, 180.0) > 60.0, f"{field}: the literal mean should be far off for a source behind, got {literal}"
    # ahead, the two forms agree
    values = intensities(0.0, "cardioid")
    assert circ.evaluate(values)["theta_fault"] == pytest.approx(0.0, abs=1e-9)
    assert lit.evaluate(values)["theta_fault"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("field, tolerance", [("cardioid", 1e-6), ("narrow", 1.5)])
def test_sources_all_round(systems, field, tolerance):
    fis = systems["fault_azimuth"]
    sources = np.concatenate([np.arange(-180.0, 180.0, 22.5),           # on every microphone
                              np.arange(-180.0, 180.0, 22.5) + 11.25,   # half-way between
                              np.arange(-180.0, 180.0, 22.5) + 5.0])    # elsewhere
    worst = 0.0
    for src in sources:
        got = fis.evaluate(intensities(src, field))["theta_fault"]
        worst = max(worst, angle_error(got, src))
        assert angle_error(got, src) < tolerance, (field, src, got)
    assert worst < tolerance


# ---------------------------------------------------------------------------------------
# The hierarchy file
# ---------------------------------------------------------------------------------------
def test_hierarchy_file():
    data = yaml.safe_load((RULEBASES / "diagnostic_robot.yaml").read_text())
    assert data["rulebases"] == {
        "fault_azimuth": "fault_azimuth.yaml", "navigation": "navigation.yaml",
        "static_avoidance": "static_avoidance.yaml", "dynamic_avoidance": "dynamic_avoidance.yaml",
        "necessity": "necessity.yaml", "urgency": "urgency.yaml",
        "equipment_protection": "equipment_protection.yaml",   # issue 10: the last stage of every step
    }
    assert data["switching"]["avoid_threshold"] == T.T_AVOID
    sb = data["safety_boundary"]
    assert sb["k_s"] == 2.0
    assert data["equipment"]["protection_margin_m"] == 0.3
    r_sta = sb["v_max_mps"] ** 2 / (2 * sb["a_max_mps2"]) + sb["v_max_mps"] * sb["t_delay_s"] + sb["sensor_error_m"]
    assert 0.1 < r_sta < 1.0, r_sta
    assert sb["v_max_mps"] == pytest.approx(0.1)   # the desired speed of every paper test


def test_hierarchy_loads_with_the_controller():
    hierarchy = pytest.importorskip("fuzzy_diag.scenarios.hierarchy")
    h = hierarchy.load_hierarchy(RULEBASES / "diagnostic_robot.yaml")
    assert set(h.systems) == set(hierarchy.ROLES)


def test_cli_validates_every_rule_file():
    from typer.testing import CliRunner

    from fuzzy_diag.cli.main import app

    files = [str(p) for p in sorted(RULEBASES.glob("*.yaml"))]
    result = CliRunner().invoke(app, ["validate", *files])
    assert result.exit_code == 0, result.output


def test_the_forward_sector_never_averages_to_no_turn(systems):
    """Issue 10: with one pass_side for Z, SP and SN the steering over the whole forward
    sector (|theta_obs| < 30) has that side's sign and at least L2, at every boundary
    distance. The paper's cells averaged to ~0 between rows N and M (static-3 hit its
    pillar) and between Z and SP/SN (a generated world hit its obstacle)."""
    stat = systems["static_avoidance"]
    obs, d = np.meshgrid(np.linspace(-29.0, 29.0, 59), np.linspace(0.0, 1.0, 41))
    obs, d = obs.ravel(), d.ravel()
    for side, fault, turn in itertools.product((1.0, -1.0), (-90.0, 90.0), (0.0, 0.5)):   # the fault on either side
        s = stat.evaluate({"breached": np.full_like(obs, centre(stat, "breached", "PC")), "theta_obs": obs,
                           "d_boundary": d, "delta_theta": np.full_like(obs, 120.0),
                           "pass_side": np.full_like(obs, side), "theta_fault": np.full_like(obs, fault),
                           "turn_clearance": np.full_like(obs, turn), "give_way": np.zeros_like(obs)})["steering"]
        assert np.all(side * s >= stat.constants["L2"] - TOL), s
