"""Issue 10's failure modes: each a generated world in which the controller failed before
the fix, and the behaviour that must hold now (read from the run's metrics and log).

The worlds are in tests/data/failure_modes/ (copies of `fuzzy-diag worlds generate`
output, seed 1000, the tuning seed; 4: seed 1005); each file's header says what the controller did
there before issue 10. A property of the protection stage itself is tested on its rule
file: no combination of the other controllers' outputs can make the robot advance toward
equipment ahead from inside the protection boundary.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

import fuzzyspec
from fuzzy_diag.scenarios import preprocessing as pre
from fuzzy_diag.scenarios.controller import AVOID_DYNAMIC, NAVIGATION, HierarchicalController
from fuzzy_diag.scenarios.prepare import prepare
from fuzzy_diag.scenarios.runner import run
from fuzzy_diag.scenarios.world import load_world

WORLDS = Path(__file__).resolve().parent / "data" / "failure_modes"
RULEBASES = Path(__file__).resolve().parent.parent / "rulebases"
CLEAN = 0.05  # m, the clean-success clearance


def run_world(name: str):
    return run(load_world(WORLDS / f"{name}.yaml"))


def assert_clean(result) -> None:
    m = result.metrics
    assert m["outcome"] == "arrived", m["outcome"]
    assert m["clean_success"], (m["min_equipment_clearance_m"], m["min_obstacle_clearance_m"])


def test_protection_never_lets_the_robot_advance_toward_equipment_ahead():
    """Inside the boundary with the equipment within 45 deg of ahead the traction is at most
    min(traction asked for, N_CAP), whatever the other inputs (10,000 random points)."""
    fis = fuzzyspec.load(RULEBASES / "equipment_protection.yaml")
    cap = fis.constants["N_CAP"]
    rng = np.random.default_rng(7)
    n = 10_000
    asked = rng.uniform(-0.2, 0.1, n)
    out = fis.evaluate({
        "d_boundary": np.zeros(n),
        "theta_boundary": rng.uniform(-45.0, 45.0, n),
        "delta_theta": rng.uniform(0.0, 180.0, n),
        "theta_fault": rng.uniform(-180.0, 180.0, n),
        "theta_obs": rng.uniform(-180.0, 180.0, n),
        "steering_in": rng.uniform(-26.57, 26.57, n),
        "traction_in": asked,
    })
    assert np.all(out["traction"] <= np.minimum(asked, cap) + 1e-12)


def test_protection_passes_commands_through_away_from_equipment():
    """Far from equipment the stage changes nothing (it is a backstop, not a second controller)."""
    fis = fuzzyspec.load(RULEBASES / "equipment_protection.yaml")
    rng = np.random.default_rng(8)
    n = 2_000
    asked_steer, asked_traction = rng.uniform(-25, 25, n), rng.uniform(-0.1, 0.1, n)
    out = fis.evaluate({
        "d_boundary": rng.uniform(0.7, 5.0, n), "theta_boundary": rng.uniform(-180, 180, n),
        "delta_theta": rng.uniform(0, 180, n), "theta_fault": rng.uniform(-180, 180, n),
        "theta_obs": rng.uniform(-180, 180, n), "steering_in": asked_steer, "traction_in": asked_traction,
    })
    np.testing.assert_allclose(out["steering"], asked_steer, atol=1e-12)
    np.testing.assert_allclose(out["traction"], asked_traction, atol=1e-12)


def test_1_inside_the_boundary_the_robot_does_not_creep_into_the_equipment():
    result = run_world("1_creeps_into_equipment")
    assert_clean(result)
    # and wherever it was on/inside the boundary facing the equipment, it was not driving on
    for s in result.samples:
        d = s.decision
        if d.d_boundary == 0.0 and abs(d.theta_boundary) <= 45.0:
            assert d.traction <= 0.0, (s.t, d.traction)


def test_2_at_the_boundary_near_the_fault_the_robot_stops_clear_of_the_equipment():
    assert_clean(run_world("2_creeps_near_the_fault"))


def test_3_facing_away_the_robot_turns_at_full_lock():
    result = run_world("3_half_lock_turn")
    assert_clean(result)
    assert abs(result.samples[0].decision.theta_fault) > 135.0   # the situation of the failure: fault behind
    turn = [s.decision.steering_deg for s in result.samples if s.t < 4.0]
    # one way round, near full lock (L6 = 25 deg, blended a little near the wall), not L3 = 15
    assert all(t < -20.0 for t in turn) and min(turn) <= -24.9


def test_5_the_robot_does_not_stand_in_a_crossing_obstacles_path():
    result = run_world("5_stops_in_a_crossing_path")
    assert_clean(result)
    assert not result.metrics["obstacle_contact"]


def test_4_static_avoidance_does_not_turn_into_the_gap_by_a_wall():
    """The pillar's right side is closed by the wall (0.40 m gap): the avoidance turns left,
    passes it and the robot arrives (before the fix: right, stalled at the wall 2.06 m off)."""
    result = run_world("4_avoids_toward_the_wall")
    assert_clean(result)
    first = []
    for s in result.samples:
        if s.decision.mode != NAVIGATION:
            first.append(s.decision.steering_deg)
        elif first:
            break
    assert first and sum(first) > 0.0, "the first avoidance must turn left, away from the closed gap"


def test_6_the_robot_does_not_turn_into_an_obstacle_coming_from_its_side():
    result = run_world("6_turns_into_the_obstacle")
    assert_clean(result)
    for s in result.samples:
        d = s.decision
        for a in d.assessments:
            # while avoiding it and it is on one side, closing in, the robot never drives toward it
            if (d.mode != NAVIGATION and a.name == d.priority and a.breached < 1.0
                    and 30.0 < abs(a.theta_obs) < 150.0 and d.traction > 0.0):
                assert d.steering_deg * math.copysign(1.0, a.theta_obs) <= 1.0, (s.t, d.steering_deg, a.theta_obs)


def test_7_the_mode_does_not_chatter():
    result = run_world("7_mode_chatter")
    assert_clean(result)
    assert result.metrics["mode_switches"] <= 20      # 283 before the fix
    dwell = 1.0 - 1e-9                                # switching.min_dwell_s of the shipped hierarchy
    modes = [(s.t, s.decision.mode) for s in result.samples]
    starts = [t for (t, m), (_, prev) in zip(modes[1:], modes) if m != prev] + [result.duration]
    spans = [b - a for a, b in zip(starts, starts[1:])]
    entered = [m for (t, m), (_, prev) in zip(modes[1:], modes) if m != prev]
    # every avoidance, once entered, lasts at least the minimum dwell before navigation resumes
    for mode, span, nxt in zip(entered, spans, entered[1:] + [None]):
        if mode != NAVIGATION and nxt == NAVIGATION:
            assert span >= dwell, (mode, span)


# -- stalls (issue 10, branch arrive): a robot stopped at the boundary away from the fault --------
# The turning lock the controllers had when stall A was found (navigation L6 and the stage's
# LOCK_DEG, 25 deg): at today's 26.5 deg the robot of this world turns away before the
# boundary and never meets the steep wall that the creep-out rule is about.
STALL_A_LOCK = ["rules.navigation.constants.L6=25", "rules.equipment_protection.constants.LOCK_DEG=25"]


def test_stall_a_protection_lets_the_robot_creep_out_while_it_turns_it_away():
    """The stage's own turn-away counts as turning away: the robot is not braked to a stop
    while protection steers it off an oblique wall (stalled 126 cm from the fault before)."""
    prepared = prepare(WORLDS / "stall_a_braked_while_turning_away.yaml", STALL_A_LOCK)
    result = run(prepared.world, hierarchy=prepared.hierarchy)
    assert_clean(result)
    crept = [s for s in result.samples
             if s.decision.d_boundary == 0.0 and 55.0 <= abs(s.decision.theta_boundary) <= 75.0
             and s.decision.traction > 0.0]
    assert crept, "never crept along the boundary with the wall steeply ahead"
    for s in crept:   # creeping only while turning hard away from the wall
        d = s.decision
        assert d.steering_deg * math.copysign(1.0, d.theta_boundary) <= -20.0, (s.t, d.steering_deg)
    for s in result.samples:   # and never toward equipment within 45 deg of ahead
        d = s.decision
        if d.d_boundary == 0.0 and abs(d.theta_boundary) <= 45.0:
            assert d.traction <= 0.0, (s.t, d.traction)


def test_stall_b_near_the_fault_wall_the_robot_curves_in_to_meet_it():
    """Within a metre of the fault's wall the robot steers to meet it square at the fault
    rather than heading straight for it (stopped obliquely 32 cm from it before)."""
    result = run_world("stall_b_oblique_arrival")
    assert_clean(result)
    assert result.metrics["mode_switches"] == 0          # navigation alone did it


def test_stall_c_a_robot_at_the_boundary_is_not_braked_for_good_between_brake_and_creep():
    """The wall 48 deg ahead at the boundary, turning away at full lock: with the old
    HeadOn-Steep blend (STEEP_DEG 55) the mean of brake and creep stopped the robot there for
    good; now it creeps out, turning, and reaches the fault clean."""
    before = _run_with("stall_c_stopped_in_the_brake_creep_blend", ["rules.equipment_protection.constants.STEEP_DEG=55"])
    assert before.metrics["outcome"] == "stalled"
    last = before.samples[-1].decision
    assert last.d_boundary < 0.02 and 45.0 < abs(last.theta_boundary) < 55.0    # Inside, in the blend
    assert last.steering_deg * math.copysign(1.0, last.theta_boundary) <= -26.0   # turning away, at the lock
    assert_clean(run_world("stall_c_stopped_in_the_brake_creep_blend"))


def _protection_before_stall_d() -> list[str]:
    """--set items that give equipment_protection.yaml its rules from before stall cause D:
    the rules for an obstacle aside (AheadAside*) act as the ones for an obstacle in the way
    (pass the controller's steering; brake unless it turns away)."""
    doc = yaml.safe_load((RULEBASES / "equipment_protection.yaml").read_text())
    items = []
    for i, rule in enumerate(doc["rules"]):
        if "AheadAside" in str(rule["if"]):
            output = "steering" if "steering" in rule["then"] else "traction"
            old = "steering_in" if output == "steering" else "min(traction_in, N_CAP)"
            items.append(f"rules.equipment_protection.rules.{i}.then.{output}={old}")
    assert len(items) == 4, items
    return items


def test_stall_d_between_a_shallow_wall_and_an_obstacle_aside_the_robot_creeps_on():
    """Inside the boundary, the wall nearly parallel on one side, the pillar aside on the
    other and the fault ahead between them: the robot is turned to parallel and creeps on to
    the fault (before: braked because static avoidance steered toward the wall; stopped for good)."""
    before = _run_with("stall_d_between_a_shallow_wall_and_an_obstacle", _protection_before_stall_d())
    assert before.metrics["outcome"] == "stalled"
    last = before.samples[-1].decision
    assert last.d_boundary < 0.02 and 65.0 < abs(last.theta_boundary) < 90.0
    assert 45.0 < abs(last.assessments[0].theta_obs) < 90.0
    assert last.theta_boundary * last.assessments[0].theta_obs < 0.0          # wall and obstacle on opposite sides
    assert_clean(run_world("stall_d_between_a_shallow_wall_and_an_obstacle"))


@pytest.mark.parametrize("wall_side", [1.0, -1.0])
def test_protection_inside_a_shallow_wall_with_the_obstacle_aside_turns_to_parallel_and_creeps(wall_side):
    """The rule-file property behind stall D: whatever the controller asks (here: toward the
    wall), with the equipment 75-82 deg off the heading inside the boundary (Shallow alone),
    the fault elsewhere, and the obstacle 60-88 deg off on either side (aside; toward 90 deg
    the rules for an obstacle abeam take over, which turn away too), the stage steers away
    from the wall and lets the robot creep; with the obstacle within 30 deg of ahead the
    controller's steering passes and a request toward the wall is braked."""
    fis = fuzzyspec.load(RULEBASES / "equipment_protection.yaml")
    rng = np.random.default_rng(11)
    n = 2_000
    toward_wall = wall_side * rng.uniform(2.0, 26.0, n)
    def evaluate(theta_obs):
        return fis.evaluate({
            "d_boundary": np.zeros(n),
            "theta_boundary": wall_side * rng.uniform(75.0, 82.0, n),
            "delta_theta": rng.uniform(65.0, 180.0, n),            # Large: the fault is not on that wall
            "theta_fault": rng.uniform(-30.0, 30.0, n),
            "theta_obs": theta_obs,
            "steering_in": toward_wall,
            "traction_in": np.full(n, 0.08),
        })
    aside = evaluate(rng.choice([-1.0, 1.0], n) * rng.uniform(60.0, 88.0, n))
    assert np.all(aside["steering"] * wall_side < 0.0)                     # away from the wall
    assert np.all(aside["traction"] > 0.0)                                 # moving: it can turn
    in_the_way = evaluate(rng.uniform(-30.0, 30.0, n))
    assert np.allclose(in_the_way["steering"], toward_wall)
    assert np.all(in_the_way["traction"] < 0.0)


# Moving-obstacle causes found on the tuning worlds (seeds 1000-1001), each fixed in
# dynamic_avoidance.yaml or scenarios/preprocessing.py (the dodge) and tested here.
def _dodging(result):
    """(sample, priority assessment) for every step spent in dynamic avoidance."""
    for s in result.samples:
        d = s.decision
        if d.mode == AVOID_DYNAMIC:
            yield s, next(a for a in d.assessments if a.name == d.priority)


def test_wait_a_a_robot_letting_a_walker_pass_stops_short_of_its_path():
    """A head-on walker: the robot stops to let it by and, braking at NB (-0.10), is still
    standing 5 cm clear of it when it passes (at the old -0.05: 4.6 cm, not clean)."""
    name = "wait_a_stops_short_of_a_head_on_path"
    # the S level's braking (wait_b below) rescues this robot too: the old P5 there as well
    s_level = [f"rules.dynamic_avoidance.tables.Dodge traction (S level).rows.0.cells.{k}=P5" for k in ("BL", "B", "BR")]
    before = _run_with(name, ["rules.dynamic_avoidance.constants.NB=-0.05", "rules.dynamic_avoidance.constants.NBE=-0.10"]
                       + s_level)
    assert before.metrics["outcome"] == "arrived" and not before.metrics["clean_success"]
    assert before.metrics["min_obstacle_clearance_m"]["overall"] < CLEAN
    result = run_world(name)
    assert_clean(result)
    closest = min(result.samples, key=lambda s: min(a.distance for a in s.decision.assessments))
    assert closest.decision.mode == AVOID_DYNAMIC and closest.speed < 0.005   # standing, letting it pass


def test_8_a_way_out_ahead_is_taken_at_full_speed():
    result = run_world("8_caught_while_carrying_on")
    assert result.metrics["outcome"] == "arrived" and not result.metrics["obstacle_contact"]
    ahead = [(s, a) for s, a in _dodging(result) if abs(a.dodge) <= 22.5 and a.breached < 1.0]
    assert ahead   # the situation of the failure: carrying on, inside the safety boundary
    for s, a in ahead:
        # the prediction behind "carry on" assumes v_max: the dodge asks for P6 (cruise 0.1 m/s)
        assert s.decision.mode_traction >= 0.099, (s.t, a.dodge, s.decision.mode_traction)


def test_9_the_way_out_does_not_lead_into_near_equipment():
    result = run_world("9_dodges_into_the_wall")
    assert_clean(result)
    for s, a in _dodging(result):
        d = s.decision
        if d.d_boundary < 0.45 and abs(a.dodge) < 112.5 and a.dodge != 0.0:   # a turning way out, the wall near
            # it turns away from the equipment, never toward it (0: carry straight on, as predicted)
            assert abs(((a.dodge - d.theta_boundary) + 180.0) % 360.0 - 180.0) >= 90.0, (s.t, a.dodge, d.theta_boundary)


def test_10_behind_a_slow_walker_the_robot_still_reaches_the_fault():
    # stalled 0.57 m from the fault before the fixes of this section; the swerving itself
    # (10 mode switches) remains: see the world file's header
    assert_clean(run_world("10_swerves_behind_a_slow_walker"))


# -- stalls found on the tuning worlds of seed 1600 (issue 10, second session) ---------------
def _paper_beside_cells() -> list[str]:
    """--set items that put the paper's Table 3 cells back in the beside columns (MP -L1,
    MN +L1, HP 0, HN 0) of both steering tables, every row (F/M and N/VN, each with the
    full-lock turn toward the obstacle blocked and clear)."""
    items = []
    for table, l1 in (("Table 3 (PC level)", "L1"), ("Table 3 (E level, enhanced)", "L1E")):
        for row in (0, 1, 2, 3):
            cells = f"rules.static_avoidance.tables.{table}.rows.{row}.cells"
            items += [f"{cells}.MP=-{l1}", f"{cells}.MN=+{l1}", f"{cells}.HP=0", f"{cells}.HN=0"]
    return items


def _run_with(name: str, items: list[str]):
    prepared = prepare(WORLDS / f"{name}.yaml", items)
    return run(prepared.world, hierarchy=prepared.hierarchy)


def test_11_beside_an_obstacle_near_the_fault_the_robot_steers_for_the_fault():
    """With a pillar beside the fault's approach, static avoidance steers toward the fault
    (never toward the pillar's side) instead of turning away from the pillar into the wall."""
    # The failure needs the release threshold it was found with too: leaving avoidance at
    # 0.47 (issue 10, third round) also hands this robot back to navigation in time.
    # And the protection stage's rules from before stall cause D, which rescue it now as well.
    with_paper_cells = _run_with("11_turns_away_into_the_faults_wall",
                                 _paper_beside_cells() + ["hierarchy.switching.release_threshold=0.4"]
                                 + _protection_before_stall_d())
    assert with_paper_cells.metrics["outcome"] == "stalled"        # the failure, reproduced
    assert with_paper_cells.metrics["final_fault_distance_m"] > 0.5
    result = run_world("11_turns_away_into_the_faults_wall")
    assert_clean(result)
    beside = [s.decision for s in result.samples if s.decision.mode == "avoid_static"
              and 60.0 <= abs(s.decision.assessments[0].theta_obs) <= 120.0]   # MP/MN/HP/HN alone from 60 deg
    assert beside, "the pillar was never beside the robot in avoidance"
    # What static avoidance asked for on those steps (equipment protection, which comes
    # after it, may still turn the robot off the wall): pass_side is not read there; the
    # full-lock turn toward the pillar taken as blocked (turn_clearance 0), where the file
    # never turns toward it.
    fis = fuzzyspec.load(RULEBASES / "static_avoidance.yaml")
    asked = fis.evaluate({
        "breached": np.array([d.assessments[0].breached for d in beside]),
        "theta_obs": np.array([d.assessments[0].theta_obs for d in beside]),
        "d_boundary": np.array([d.d_boundary for d in beside]),
        "delta_theta": np.array([d.delta_theta for d in beside]),
        "theta_fault": np.array([d.theta_fault for d in beside]),
        "pass_side": np.ones(len(beside)),
        "turn_clearance": np.zeros(len(beside)), "give_way": np.zeros(len(beside)),
    })["steering"]
    pillar_side = np.sign([d.assessments[0].theta_obs for d in beside])
    fault = np.array([d.theta_fault for d in beside])
    assert np.all(asked * pillar_side <= 1e-9)                     # never toward the pillar
    away = fault * pillar_side < -5.0                              # the fault on the far side
    assert np.any(away) and np.all(asked[away] * np.sign(fault[away]) > 0.0)   # there: toward the fault


def test_12_a_turn_away_from_a_wall_uses_the_whole_lock():
    """The turn the fairness check promises (the steering lock) is the turn the controller
    makes: at 25 deg the robot met the boundary mid-turn and stalled."""
    # reproduced with the controller it was found with: the 25 deg lock and the old
    # HeadOn-Steep blend (STEEP_DEG 55; since stall C the robot creeps out of it even at 25 deg)
    short = _run_with("12_turns_short_of_the_lock", STALL_A_LOCK + ["rules.equipment_protection.constants.STEEP_DEG=55"])
    assert short.metrics["outcome"] == "stalled"                   # the failure, reproduced
    result = run_world("12_turns_short_of_the_lock")
    assert_clean(result)
    lock = math.degrees(result.world.profile.max_steering_rad)
    assert max(abs(s.steering) for s in result.samples[:200]) >= math.radians(lock - 0.1)


# -- issue 10, fifth round: the swept full-lock turn (turn_check) --------------------------------
def _beside_cells_blocked() -> list[str]:
    """--set items that give static avoidance's "turn_clearance: Clear" rows the Blocked rows'
    HP/HN cells (never toward the obstacle's side), as before the turn check."""
    items = []
    for table, e in (("Table 3 (PC level)", ""), ("Table 3 (E level, enhanced)", "E")):
        for row in (1, 3):
            cells = f"rules.static_avoidance.tables.{table}.rows.{row}.cells"
            items += [f"{cells}.HP=max(-L3{e}, min(0, K_SEEK * theta_fault))",
                      f"{cells}.HN=max(0, min(L3{e}, K_SEEK * theta_fault))"]
    return items


def _min_obstacle_clearance(result) -> float:
    return result.metrics["min_obstacle_clearance_m"]["overall"]


def test_turn_a_beside_an_obstacle_with_the_wall_ahead_the_robot_turns_for_the_fault_when_the_turn_clears():
    """Boxed: the pillar abeam, the fault beyond it, the wall ahead on the other side. Held
    straight beside the pillar the robot stopped at the wall; with the full-lock turn toward the
    pillar's side clear of it, static avoidance turns for the fault and the robot arrives."""
    # navigation's fault-behind turn keeping its side (slide_a below) rescues this robot too:
    # that put back as well
    before = _run_with("turn_a_boxed_beside_an_obstacle", _beside_cells_blocked() + ["rules.navigation.constants.K_KEEP=0"])
    assert before.metrics["outcome"] == "stalled"                      # the failure, reproduced
    assert before.samples[-1].decision.d_boundary < 0.02                # at the protection boundary
    assert before.metrics["final_fault_distance_m"] > 0.5
    assert_clean(run_world("turn_a_boxed_beside_an_obstacle"))


def test_tie_a_an_obstacle_dead_ahead_is_passed_on_the_side_whose_full_lock_turn_clears(monkeypatch):
    """The pillar 5 deg off, 26 cm ahead: the fault's side (the old tie-break) sweeps within
    3 cm of it and the robot hit it; the side whose full-lock turn leaves more room passes."""
    from fuzzy_diag.scenarios import preprocessing

    now = run_world("tie_a_turns_where_the_lock_clears")
    assert_clean(now)
    monkeypatch.setattr(preprocessing, "PASS_TURN_PREFER_M", math.inf)   # never decide a tie by the turns
    before = run_world("tie_a_turns_where_the_lock_clears")
    assert before.metrics["outcome"] == "collision"
    first = next(s.decision for s in now.samples if s.decision.mode == "avoid_static")
    assert abs(first.assessments[0].theta_obs) < preprocessing.PASS_TIE_DEG   # a tie: no natural side
    assert first.steering_deg * first.theta_fault < 0.0                       # turning away from the fault's side


def test_wait_b_outside_the_safety_boundary_a_robot_letting_an_obstacle_pass_brakes():
    """A head-on walker, the way out behind: with the S level's P5 the robot drove on toward the
    walker's path and was passed at 4.5 cm; braking at the S level too keeps 5 cm."""
    items = [f"rules.dynamic_avoidance.tables.Dodge traction (S level).rows.0.cells.{k}=P5" for k in ("BL", "B", "BR")]
    before = _run_with("wait_b_drove_on_at_the_s_level", items)
    assert _min_obstacle_clearance(before) < 0.05
    now = run_world("wait_b_drove_on_at_the_s_level")
    assert_clean(now)
    assert _min_obstacle_clearance(now) > _min_obstacle_clearance(before)


def test_late_a_a_still_obstacle_ahead_is_avoided_while_a_full_lock_turn_still_clears_it():
    """A walker stopped ahead: the necessity stayed below T_avoid until either full-lock turn
    passed it within 5 cm (2.9 cm); escape_margin_m enters avoidance in time."""
    before = _run_with("late_a_closed_on_a_stopped_walker", ["hierarchy.switching.escape_margin_m=0"])
    assert _min_obstacle_clearance(before) < 0.05
    now = run_world("late_a_closed_on_a_stopped_walker")
    assert_clean(now)
    entered = [s.decision for s in now.samples if s.decision.mode == "avoid_static"
               and s.decision.necessity < 0.5 and s.decision.priority == "walker"]
    assert entered, "avoidance of the stopped walker never began below T_avoid (the escape trigger)"


def test_course_a_a_moving_obstacle_is_avoided_once_carrying_on_would_meet_it():
    """A walker crossing from behind-right: the necessity reached T_avoid so late that the walker
    passed at 0.02 cm; course_margin_m enters dynamic avoidance while the necessity is still
    low, as soon as the carry-on prediction passes the walker within 10 cm."""
    before = _run_with("course_a_crossing_walker_seen_late", ["hierarchy.switching.course_margin_m=0"])
    assert _min_obstacle_clearance(before) < 0.05
    first_before = next(s for s in before.samples if s.decision.mode == "avoid_dynamic")
    assert first_before.decision.necessity >= 0.5                      # only the necessity started it
    now = run_world("course_a_crossing_walker_seen_late")
    assert_clean(now)
    first = next(s for s in now.samples if s.decision.mode == "avoid_dynamic")
    assert first.decision.necessity < 0.5 and first.t < first_before.t
    walker = next(a for a in first.decision.assessments if a.name == "walker")
    assert walker.carry_on < 0.10                                       # what started it


def test_give_a_avoiding_a_still_obstacle_the_robot_gives_way_to_a_walker(monkeypatch):
    """In static avoidance of a pillar with a walker coming head-on: without giving way the robot
    drove round the pillar into the walker's path (passed at 1.7 cm); giving way (carrying on
    meets the walker, standing lets it by) it stands until the walker is by."""
    now = run_world("give_a_drove_round_a_pillar_into_a_walker")
    assert_clean(now)
    giving = [s.decision for s in now.samples if s.decision.mode == "avoid_static"
              and any(a.give_way for a in s.decision.assessments)]
    assert giving, "the robot never gave way while avoiding the pillar"
    n_give = fuzzyspec.load(RULEBASES / "static_avoidance.yaml").constants["N_GIVE"]
    assert all(d.traction <= n_give + 1e-12 for d in giving)
    monkeypatch.setattr(HierarchicalController, "_give_way", lambda self, *args: False)
    before = run_world("give_a_drove_round_a_pillar_into_a_walker")
    assert _min_obstacle_clearance(before) < 0.05                      # the failure, reproduced


def test_abeam_a_a_fault_just_past_abeam_beside_its_wall_is_turned_to_the_long_way():
    """The fault 100 deg off the heading on a wall 0.43 m away on that side: with the
    equipment side counting fully only from 120 deg the robot turned toward the fault, into
    its wall, and stopped there 0.75 m short; counting fully from 105 deg it turns away,
    round, and arrives."""
    before = _run_with("abeam_a_turned_into_the_faults_wall", ["rules.navigation.constants.BEHIND_SPAN_DEG=30"])
    assert before.metrics["outcome"] == "stalled" and before.metrics["final_fault_distance_m"] > 0.5
    assert before.samples[5].decision.steering_deg < -20.0             # the first turn: right, toward the fault
    now = run_world("abeam_a_turned_into_the_faults_wall")
    assert_clean(now)
    assert now.samples[5].decision.steering_deg > 20.0                 # left, away from the wall


def _lock_flips(result) -> int:
    """Steps on which navigation's steering went from one lock to the other."""
    nav = [s.decision.steering_deg for s in result.samples if s.decision.mode == NAVIGATION]
    return sum(1 for a, b in zip(nav, nav[1:]) if a * b < 0.0 and min(abs(a), abs(b)) > 20.0)


def test_slide_a_with_the_fault_behind_the_turn_under_way_keeps_its_side():
    """The fault behind, a wall ~1.1 m off where the two turn preferences balance: the full-lock
    turn flipped side every few centimetres and the robot drove out of the cell's open side
    (stalled 3.6 m from the fault); keeping the turn under way, it turns round and arrives."""
    # (with the fault-behind ramp of then, fully from 120 deg: the sixth round's 105 also
    # changes how this robot fails without K_KEEP, timing out instead of stalling)
    before = _run_with("slide_a_out_of_the_open_side", ["rules.navigation.constants.K_KEEP=0",
                                                        "rules.navigation.constants.BEHIND_SPAN_DEG=30"])
    assert before.metrics["outcome"] == "stalled" and before.metrics["final_fault_distance_m"] > 2.0
    assert min(s.y for s in before.samples) < -0.5                      # out of the cell (its open side is y = 0)
    assert _lock_flips(before) > 30
    now = run_world("slide_a_out_of_the_open_side")
    assert_clean(now)
    assert _lock_flips(now) < 5


@pytest.mark.parametrize("name, side_now", [("gap_a_stalled_in_a_gap_with_no_room_to_steer", -1.0),
                                            ("gap_b_grazed_a_pillar_in_a_narrow_gap", -1.0)])
def test_gap_a_b_a_gap_to_the_wall_with_no_room_to_steer_is_not_taken(monkeypatch, name, side_now):
    """A pillar 0.45-0.50 m from the fault's wall: wide enough for the robot passing parallel
    (0.445 m), not for one steering through at an angle. Counted open (no slack) the robot
    turned into the gap and stalled at the boundary (gap_a, 0.74 m short) or grazed the pillar
    (gap_b, 3.1 cm); with preprocessing.PASS_GAP_SLACK_M the first avoidance turns the other
    way, round the pillar's open side, and the robot arrives clean."""
    now = run_world(name)
    assert_clean(now)
    first = next(s.decision for s in now.samples if s.decision.mode == "avoid_static")
    assert math.copysign(1.0, first.steering_deg) == side_now
    monkeypatch.setattr(pre, "PASS_GAP_SLACK_M", 0.0)
    before = run_world(name)
    assert not before.metrics["clean_success"]                           # the failure, reproduced
    assert before.metrics["outcome"] == "stalled" or _min_obstacle_clearance(before) < 0.05
    first = next(s.decision for s in before.samples if s.decision.mode == "avoid_static")
    assert math.copysign(1.0, first.steering_deg) == -side_now           # into the gap


def test_give_b_navigating_past_a_pillar_the_robot_gives_way_to_a_crossing_walker(monkeypatch):
    """The priority a pillar that does not call for avoidance, a walker crossing on a collision
    course: without navigation's give-way the robot drove on and the walker hit it; with it the
    robot brakes at N_GIVE while the walker closes, lets it by, and arrives clean."""
    now = run_world("give_b_navigated_past_a_pillar_into_a_crossing_walker")
    assert_clean(now)
    giving = [s.decision for s in now.samples if s.decision.mode == NAVIGATION
              and any(a.give_way for a in s.decision.assessments)]
    assert giving, "the robot never gave way while navigating"
    assert all(d.priority == "pillar" for d in giving)                  # the walker was not the priority
    n_give = fuzzyspec.load(RULEBASES / "navigation.yaml").constants["N_GIVE"]
    assert all(d.mode_traction == n_give for d in giving)
    run_rules = HierarchicalController._run
    monkeypatch.setattr(HierarchicalController, "_run", lambda self, role, values: run_rules(
        self, role, dict(values, give_way=0.0) if role == "navigation" else values))
    before = run_world("give_b_navigated_past_a_pillar_into_a_crossing_walker")
    assert before.metrics["outcome"] == "collision"                      # the failure, reproduced
    assert before.metrics["contact"]["obstacles"] == ["walker"]
