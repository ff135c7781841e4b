"""The random-world generator and its fairness checks (issue 10)."""

import json
import math
import textwrap

import pytest
from typer.testing import CliRunner

from fuzzy_diag.cli.main import app
from fuzzy_diag.scenarios import encounters, fairness, generate
from fuzzy_diag.scenarios.world import load_world, world_from_text

CHECKS = [fairness.fault_is_reachable, fairness.approach_stays_open, fairness.start_is_clear, fairness.can_turn_away,
          fairness.standing_robot_untouched, fairness.obstacles_keep_apart]

WORLD = """\
schema_version: 1
name: fair
description: a hand-made world for one fairness check
seed: 1
world: {width_m: WIDTH, height_m: 3.0, equipment_walls: [left, top, right], protection_margin_m: MARGIN}
fault: {position: {x: FX, y: FY}, strength: 1.0}
sensing: {microphone_noise_rel: 0.0}
robot: {profile: robocar-1-10, start: {x: SX, y: SY, heading_deg: SH}}
controller: {hierarchy: builtin:diagnostic_robot}
sim:
  step_s: 0.05
  time_limit_s: 60
  end: {arrive_radius_m: 0.3, stopped_speed_mps: 0.002, stopped_for_s: 1.0}
"""


def hand_world(tmp_path, *, width=3.0, margin=0.3, fault=(1.5, 3.0), start=(1.5, 1.0, 90.0), obstacles=""):
    text = (WORLD.replace("WIDTH", str(width)).replace("MARGIN", str(margin))
            .replace("FX", str(fault[0])).replace("FY", str(fault[1]))
            .replace("SX", str(start[0])).replace("SY", str(start[1])).replace("SH", str(start[2])))
    if obstacles:
        text += "obstacles:\n" + textwrap.indent(textwrap.dedent(obstacles), "  ")
    return world_from_text(text, tmp_path / "fair.yaml")


# -- each fairness check ------------------------------------------------------------------------
def test_a_fault_is_reachable_unless_the_protection_margin_keeps_the_robot_out_of_its_corner(tmp_path):
    assert fairness.fault_is_reachable(hand_world(tmp_path, fault=(0.0, 3.0)))       # the corner, 0.3 m margin
    assert fairness.fault_is_reachable(hand_world(tmp_path, fault=(1.5, 3.0), margin=0.45))
    # with 0.45 m to keep from both walls the front centre gets no nearer the corner than
    # (0.45 - 0.2145 / sqrt 2) * sqrt 2 = 0.42 m: beyond the 0.25 m a fair fault needs
    assert not fairness.fault_is_reachable(hand_world(tmp_path, fault=(0.0, 3.0), margin=0.45))


def test_a_pillar_at_the_fault_closes_the_approach(tmp_path):
    open_ = hand_world(tmp_path, obstacles="pillar: {radius_m: 0.2, position: {x: 1.5, y: 1.8}}\n")
    closed = hand_world(tmp_path, obstacles="pillar: {radius_m: 0.2, position: {x: 1.5, y: 2.75}}\n")
    assert fairness.approach_stays_open(open_) and not fairness.approach_stays_open(closed)
    assert fairness.fault_is_reachable(closed)  # obstacles do not count for reachability itself


def test_an_obstacle_where_it_stops_counts_for_the_approach(tmp_path):
    walker = """\
        walker: {radius_m: 0.15, position: {x: 0.5, y: 2.7}, motion: {velocity_mps: {x: 0.1, y: 0.0}, start_s: 0, stop_s: STOP}}
        """
    assert fairness.approach_stays_open(hand_world(tmp_path, obstacles=walker.replace("STOP", "3")))   # stops at x 0.8
    assert not fairness.approach_stays_open(hand_world(tmp_path, obstacles=walker.replace("STOP", "10")))  # at x 1.5


def test_the_start_must_be_outside_the_protection_region_and_off_the_obstacles(tmp_path):
    assert fairness.start_is_clear(hand_world(tmp_path, start=(1.5, 1.0, 90.0)))
    # footprint 0.2 m from the left wall: inside the 0.3 m protection region (world.py would allow it)
    assert not fairness.start_is_clear(hand_world(tmp_path, start=(0.295, 1.0, 90.0)))
    near = hand_world(tmp_path, obstacles="pillar: {radius_m: 0.2, position: {x: 1.5, y: 1.5}}\n")
    assert near.obstacles[0].position(0)[1] - 0.2 - (1.0 + 0.2145) < fairness.START_GAP_M
    assert not fairness.start_is_clear(near)


def test_turning_away_needs_full_lock_and_fails_facing_into_a_corner(tmp_path):
    # 0.9 m from the right wall, facing it: the full-lock (R 0.5 m) turn clears, a gentler one would not
    facing_wall = hand_world(tmp_path, start=(2.1, 1.2, 0.0))
    assert fairness.can_turn_away(facing_wall)
    gentle = type(facing_wall.profile)(**{**facing_wall.profile.__dict__, "min_turning_radius_m": 1.2})
    from dataclasses import replace
    assert not fairness.can_turn_away(replace(facing_wall, profile=gentle))
    # tucked into the top-left corner, facing it
    assert not fairness.can_turn_away(hand_world(tmp_path, start=(0.62, 2.38, 135.0)))
    assert fairness.can_turn_away(hand_world(tmp_path, start=(0.62, 2.38, -45.0)))


def test_a_pillar_beside_the_start_can_block_the_turn(tmp_path):
    start = (2.1, 1.2, 0.0)  # facing the right wall, as above: it must turn left (up) or right (down)
    both_sides = """\
        up: {radius_m: 0.2, position: {x: 2.35, y: 1.75}}
        down: {radius_m: 0.2, position: {x: 2.35, y: 0.65}}
        """
    assert not fairness.can_turn_away(hand_world(tmp_path, start=start, obstacles=both_sides))


def test_a_path_through_the_standing_robot_is_unfair(tmp_path):
    through = "walker: {radius_m: 0.15, position: {x: 0.5, y: 1.0}, motion: {velocity_mps: {x: 0.1, y: 0.0}, start_s: 0, stop_s: 20}}\n"
    beside = through.replace("y: 1.0}", "y: 1.6}")
    assert not fairness.standing_robot_untouched(hand_world(tmp_path, obstacles=through))
    assert fairness.standing_robot_untouched(hand_world(tmp_path, obstacles=beside))
    # 1.6 - 0.15 - (1.0 + 0.2145) = 0.24 m; at 1.3 it would be 3.5 cm: under the 5 cm bar
    assert not fairness.standing_robot_untouched(hand_world(tmp_path, obstacles=through.replace("y: 1.0}", "y: 1.4}")))


def test_obstacles_may_not_pass_through_one_another(tmp_path):
    pillar = "pillar: {radius_m: 0.2, position: {x: 1.5, y: 2.0}}\n"
    walker = "walker: {radius_m: 0.15, position: {x: 0.5, y: Y}, motion: {velocity_mps: {x: 0.1, y: 0.0}, start_s: 0, stop_s: 20}}\n"
    assert not fairness.obstacles_keep_apart(hand_world(tmp_path, obstacles=pillar + walker.replace("Y", "2.1")))
    assert fairness.obstacles_keep_apart(hand_world(tmp_path, obstacles=pillar + walker.replace("Y", "2.5")))


# -- the generator ------------------------------------------------------------------------------
@pytest.mark.parametrize("family", generate.FAMILIES)
def test_generated_worlds_load_and_pass_every_check(tmp_path, family):
    for seed in (0, 1, 3, 17, 1234, 4999):
        for index in range(5):
            g = generate.generate_world(family, seed, index)
            path = tmp_path / f"{g.name}.yaml"
            path.write_text(g.text)
            w = load_world(path)
            assert w.name == g.name and w.spec.generated.family == family and w.spec.generated.index == index
            assert [check.__name__ for check in CHECKS if not check(w)] == []


@pytest.mark.parametrize("family", generate.FAMILIES)
def test_what_is_drawn_stays_in_its_ranges(family):
    for index in range(12):
        w = generate.generate_world(family, 11, index).world
        assert 3.0 <= w.width <= 5.0 and 3.0 <= w.height <= 5.0
        assert [wall.name for wall in w.equipment] == ["left", "top", "right"] and w.protection_margin == 0.3
        fx, fy = w.fault
        assert fx in (0.0, w.width) and 0 <= fy <= w.height or fy == w.height and 0 <= fx <= w.width
        assert 0 <= w.start[0] <= w.width and 0 <= w.start[1] <= w.height
        assert w.end.arrive_radius == 0.3 and w.step == 0.05 and w.profile.name == "robocar-1-10"
        names = sorted(o.name for o in w.obstacles)
        assert names == {"navigation": [], "static": ["pillar"], "moving": ["walker"], "mixed": ["pillar", "walker"]}[family]
        for o in w.obstacles:
            for t in o.path_times():
                x, y = o.position(t)
                assert o.radius <= x <= w.width - o.radius and o.radius <= y <= w.height - o.radius
            if o.name == "walker":
                speed = math.hypot(*o.velocity(0.0))
                assert 0.05 - 1e-3 <= speed <= 0.2 + 1e-3


def test_every_hundred_moving_worlds_hold_25_of_each_encounter_recorded_in_the_file():
    kinds = [generate.generate_world("moving", 2, i).kind for i in range(8)]
    assert kinds == list(generate.ENCOUNTERS) * 2
    g = generate.generate_world("mixed", 2, 5)
    assert g.world.spec.generated.kind == generate.ENCOUNTERS[1] and f"moving obstacle, {g.kind}" in g.world.description


def test_encounters_have_their_speeds():
    for i in range(8):
        g = generate.generate_world("moving", 5, i)
        lo, hi = generate.SPEED_MPS[g.kind]
        assert lo - 1e-3 <= math.hypot(*g.world.obstacles[0].velocity(0.0)) <= hi + 1e-3


def test_a_slow_walker_comes_to_rest_short_of_the_faults_approach():
    """Issue 10: walking on to the route's end it parked on the fault's approach, where the
    robot makes its square arrival; now it stops SLOW_AHEAD_STOPS_SHORT_M (0.6 m) before
    that end, measured along the route (drifting off it only shortens its progress)."""
    short, clear = [], []
    for family in ("moving", "mixed"):
        for i in range(3, 60, 4):   # world i is slow-ahead when i mod 4 = 3
            g = generate.generate_world(family, 21, i)
            assert g.kind == "slow-ahead"
            w = g.world
            walker = next(o for o in w.obstacles if o.name == "walker")
            rest = walker.position(walker.path_times()[-1])
            route = encounters.route_to(w.start[:2], w.fault, encounters.Cell(w.width, w.height))
            ux, uy = route.along
            short.append((route.end[0] - rest[0]) * ux + (route.end[1] - rest[1]) * uy)
            clear.append(math.dist(rest, w.fault) - walker.radius)
    assert min(short) >= encounters.SLOW_AHEAD_STOPS_SHORT_M - 1e-6
    # The route ends 0.5 m in front of the fault, so the walker's surface keeps well off the
    # arrival pose (centre 0.3 m from the wall, rear 0.51 m): before this change the
    # closest surface on these seeds was 0.30 m from the fault.
    assert min(clear) >= 0.5


def test_world_i_of_a_seed_does_not_depend_on_how_many_are_drawn(tmp_path):
    runner = CliRunner()
    for n, folder in ((3, "few"), (6, "more")):
        result = runner.invoke(app, ["worlds", "generate", "--family", "mixed", "--n", str(n), "--seed", "7",
                                     "-o", str(tmp_path / folder), "--quiet"])
        assert result.exit_code == 0, result.output
    for i in range(3):
        name = f"mixed-7-{i:04d}.yaml"
        assert (tmp_path / "few" / name).read_text() == (tmp_path / "more" / name).read_text()
    assert generate.generate_world("mixed", 7, 1).text == (tmp_path / "few" / "mixed-7-0001.yaml").read_text()
    assert generate.generate_world("mixed", 8, 1).text != generate.generate_world("mixed", 7, 1).text
    assert generate.generate_world("static", 7, 1).text != generate.generate_world("mixed", 7, 1).text


def test_the_manifest_lists_every_world_with_its_parameters_and_redraws(tmp_path):
    result = CliRunner().invoke(app, ["worlds", "generate", "--family", "moving", "--n", "5", "--seed", "3",
                                      "-o", str(tmp_path), "--quiet"])
    assert result.exit_code == 0, result.output
    data = json.loads((tmp_path / "manifest.json").read_text())
    assert (data["family"], data["seed"], data["n"]) == ("moving", 3, 5)
    assert [w["index"] for w in data["worlds"]] == list(range(5))
    total = {}
    for w in data["worlds"]:
        assert (tmp_path / w["file"]).is_file() and w["parameters"]["kind"] == w["kind"]
        assert w["parameters"]["walker"]["speed_mps"] == pytest.approx(
            math.hypot(*load_world(tmp_path / w["file"]).obstacles[0].velocity(0.0)), abs=1e-3)
        for reason, count in w["redraws"].items():
            total[reason] = total.get(reason, 0) + count
    assert total == data["redraws"]
    assert f"redraws: {sum(total.values())} in all" in result.output
    # reasons name the part redrawn and the check that failed
    assert all(reason.split(":")[0] in ("fault", "start", "obstacles", "cell") for reason in total)


def test_generate_never_overwrites_without_force(tmp_path):
    runner = CliRunner()
    args = ["worlds", "generate", "--family", "navigation", "--n", "2", "--seed", "1", "-o", str(tmp_path), "--quiet"]
    assert runner.invoke(app, args).exit_code == 0
    (tmp_path / "navigation-1-0000.yaml").write_text("mine\n")
    refused = runner.invoke(app, args)
    assert refused.exit_code == 1 and "exists; not overwriting it (give --force" in refused.output
    assert (tmp_path / "navigation-1-0000.yaml").read_text() == "mine\n"
    assert runner.invoke(app, args + ["--force"]).exit_code == 0
    assert (tmp_path / "navigation-1-0000.yaml").read_text().startswith("schema_version: 1")


def test_generate_refuses_bad_options(tmp_path):
    runner = CliRunner()
    assert runner.invoke(app, ["worlds", "generate", "--family", "maze", "--n", "2", "--seed", "1", "-o", str(tmp_path)]).exit_code == 2
    assert runner.invoke(app, ["worlds", "generate", "--family", "static", "--n", "0", "--seed", "1", "-o", str(tmp_path)]).exit_code == 2
    assert runner.invoke(app, ["worlds", "generate", "--family", "static", "--n", "1", "--seed", "-1", "-o", str(tmp_path)]).exit_code == 2
