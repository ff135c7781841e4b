"""End-to-end runs: the shipped example scenarios arrive, and the run ends are detected."""

import csv
import json
import math
from pathlib import Path

import pytest

from fuzzy_diag.scenarios.hierarchy import load_hierarchy
from fuzzy_diag.scenarios.runner import TRAJECTORY_COLUMNS, run, run_scenario
from fuzzy_diag.scenarios.world import load_world

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "scenarios" / "examples"

pytestmark = pytest.mark.skipif(not (ROOT / "rulebases" / "diagnostic_robot.yaml").exists(),
                                reason="rule files not written yet")


def metrics_of(out_dir):
    return json.loads((out_dir / "metrics.json").read_text())


@pytest.fixture(scope="module")
def navigation_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("navigation")
    times = []
    run_scenario(load_world(EXAMPLES / "navigation.yaml"), out, progress=lambda t, limit: times.append((t, limit)))
    return out, times


@pytest.fixture(scope="module")
def static_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("static")
    run_scenario(load_world(EXAMPLES / "static_obstacle.yaml"), out)
    return out


def test_navigation_arrives_at_the_fault_without_collision(navigation_run):
    out, _ = navigation_run
    m = metrics_of(out)
    assert m["outcome"] == "arrived" and m["success"] is True
    assert m["final_fault_distance_m"] <= 0.30        # the paper's success criterion
    assert m["min_equipment_clearance_m"] > 0.0
    assert m["mode_switches"] == 0 and m["avoidance_triggered"] is False
    assert m["final_pose"]["speed_mps"] < 0.002


def test_static_obstacle_is_avoided_and_the_fault_reached(static_run):
    m = metrics_of(static_run)
    assert m["outcome"] == "arrived"
    assert m["final_fault_distance_m"] <= 0.30
    assert m["min_obstacle_clearance_m"]["per_obstacle"]["pillar"] > 0.0
    assert m["min_obstacle_clearance_m"]["overall"] == m["min_obstacle_clearance_m"]["per_obstacle"]["pillar"]
    assert m["min_equipment_clearance_m"] > 0.0
    assert m["avoidance_triggered"] and m["time_in_mode_s"]["avoid_static"] > 0
    assert m["mode_switches"] >= 2  # into avoidance and back to navigation
    assert m["reference"]["min_obstacle_clearance_m"] == 0.12  # the paper's figure travels along


def test_static_run_passes_the_obstacle_on_the_right(static_run):
    """Paper Sec. 6.2: 'the robot performs rightward avoidance' (the fault lies right)."""
    rows = list(csv.DictReader((static_run / "trajectory.csv").open()))
    beside = [r for r in rows if abs(float(r["y_m"]) - 1.5) < 0.05]
    assert beside and all(float(r["x_m"]) > 1.5 + 0.2 for r in beside)


def test_trajectory_csv_has_a_row_per_step(navigation_run):
    out, _ = navigation_run
    rows = list(csv.reader((out / "trajectory.csv").open()))
    assert tuple(rows[0]) == TRAJECTORY_COLUMNS  # no obstacles: no urgency columns
    assert len(rows) - 1 == metrics_of(out)["steps"]
    t = [float(r[0]) for r in rows[1:]]
    assert t[0] == 0.0 and all(b > a for a, b in zip(t, t[1:]))


def test_static_trajectory_logs_urgency_and_priority(static_run):
    rows = list(csv.DictReader((static_run / "trajectory.csv").open()))
    assert "urgency_pillar" in rows[0]
    avoiding = [r for r in rows if r["mode"] == "avoid_static"]
    # avoidance starts at T_avoid and, with the hierarchy's hysteresis, holds down to release_threshold
    assert avoiding and float(avoiding[0]["necessity"]) >= 0.5
    release = load_hierarchy(ROOT / "rulebases" / "diagnostic_robot.yaml").switching.release_threshold
    assert all(r["priority_obstacle"] == "pillar" and float(r["necessity"]) >= release for r in avoiding)
    assert all(float(r["necessity"]) < 0.5 for r in rows if r["mode"] == "navigation")


def test_panels_are_written(navigation_run, static_run):
    for out in (navigation_run[0], static_run):
        for name in ("trajectory.png", "speed.png", "steering.png", "summary.png"):
            data = (out / name).read_bytes()
            assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_progress_reports_simulated_time_up_to_the_end(navigation_run):
    out, times = navigation_run
    assert len(times) == metrics_of(out)["steps"]
    assert all(b[0] > a[0] for a, b in zip(times, times[1:]))
    assert times[-1][0] == pytest.approx(metrics_of(out)["duration_s"])
    assert {limit for _, limit in times} == {90.0}


def test_time_limit_ends_the_run():
    world = load_world(EXAMPLES / "navigation.yaml", ["sim.time_limit_s=2"])
    result = run(world)
    assert result.outcome == "timeout" and result.steps == 40 and result.duration == pytest.approx(2.0)


def test_an_obstacle_running_into_the_robot_is_a_collision():
    # a 1 m/s obstacle straight down the robot's path: nothing can avoid it
    world = load_world(EXAMPLES / "navigation.yaml", [
        "obstacles={runner: {radius_m: 0.1, position: {x: 1.5, y: 2.0}, "
        "motion: {velocity_mps: {x: 0.0, y: -1.0}, start_s: 0, stop_s: 3}}}",
    ])
    result = run(world)
    assert result.outcome == "collision"
    assert result.min_obstacle_clearance["runner"] <= 0.0
    assert result.duration < 2.5


def test_a_gif_can_be_written(tmp_path):
    world = load_world(EXAMPLES / "navigation.yaml", ["sim.time_limit_s=3"])
    run_scenario(world, tmp_path, gif=True)
    assert (tmp_path / "run.gif").read_bytes()[:6] in (b"GIF89a", b"GIF87a")


def test_static_obstacle_straight_between_robot_and_fault():
    """Was a strict xfail until issue 10: after passing the pillar on the left the robot turned
    back toward the fault too late and touched the top equipment wall."""
    result = run(load_world(EXAMPLES / "static_obstacle.yaml", ["fault.position.x=1.5"]))
    assert result.outcome == "arrived" and result.metrics["clean_success"]


def test_a_protection_margin_the_controller_was_not_designed_for_is_refused():
    from fuzzyspec.errors import SpecError

    world = load_world(EXAMPLES / "navigation.yaml", ["world.protection_margin_m=0.5"])
    with pytest.raises(SpecError, match="protection_margin_m is 0.5 m but the controller"):
        run(world)
