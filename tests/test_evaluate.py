"""``fuzzy-diag evaluate``: the suite runner, its figures and its files (issue 10)."""

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from fuzzy_diag.cli.main import app
from fuzzy_diag.scenarios import evaluate, generate, runner
from fuzzy_diag.scenarios.prepare import prepare
from fuzzy_diag.scenarios.world import load_world

EXAMPLES = Path(__file__).resolve().parents[1] / "scenarios" / "examples"


def test_wilson_interval_matches_the_published_values():
    # Wilson (1927) / Newcombe (1998), Table I: 0/10 -> 0-0.2775, 5/10 -> 0.2366-0.7634, 10/10 -> 0.7225-1
    assert evaluate.wilson_interval(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert evaluate.wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert evaluate.wilson_interval(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    lo, hi = evaluate.wilson_interval(81, 100)
    assert lo < 0.81 < hi and hi - lo < 0.17
    assert evaluate.wilson_interval(0, 0) == (0.0, 1.0)


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    """Two hand-made worlds in a folder 'hand' (one arrives, one runs out of time) and one generated."""
    root = tmp_path_factory.mktemp("suite")
    (root / "hand").mkdir()
    text = (EXAMPLES / "navigation.yaml").read_text()
    (root / "hand" / "arrives.yaml").write_text(text.replace("name: navigation", "name: arrives"))
    (root / "hand" / "short.yaml").write_text(text.replace("name: navigation", "name: short")
                                              .replace("time_limit_s: 90", "time_limit_s: 3"))
    g = generate.generate_world("navigation", 1, 0)
    (root / "gen").mkdir()
    (root / "gen" / f"{g.name}.yaml").write_text(g.text)
    return root


@pytest.fixture(scope="module")
def evaluated(suite, tmp_path_factory):
    out = tmp_path_factory.mktemp("evaluated") / "out"
    result = CliRunner().invoke(app, ["evaluate", str(suite), "-o", str(out), "--jobs", "2"])
    assert result.exit_code == 0, result.output
    return out, result.output


def rows_of(out):
    return list(csv.DictReader((out / "results.csv").open()))


def test_every_world_below_the_folder_gets_a_row_with_its_family(evaluated, suite):
    out, _ = evaluated
    rows = {r["file"]: r for r in rows_of(out)}
    assert set(rows) == {"hand/arrives.yaml", "hand/short.yaml", "gen/navigation-1-0000.yaml"}
    assert rows["hand/arrives.yaml"]["family"] == "hand" and rows["hand/arrives.yaml"]["kind"] == "—"
    assert rows["gen/navigation-1-0000.yaml"]["family"] == "navigation"
    assert rows["gen/navigation-1-0000.yaml"]["kind"] == "none"
    assert rows["hand/arrives.yaml"]["outcome"] == "arrived" and rows["hand/arrives.yaml"]["clean_success"] == "yes"
    assert rows["hand/short.yaml"]["outcome"] == "timeout" and rows["hand/short.yaml"]["clean_success"] == "no"


def test_the_rows_are_the_runs_the_plain_runner_gives(evaluated, suite):
    out, _ = evaluated
    for row in rows_of(out):
        m = runner.run(load_world(suite / row["file"])).metrics
        assert row["outcome"] == m["outcome"] and int(row["steps"]) == m["steps"]
        assert float(row["final_fault_distance_m"]) == pytest.approx(m["final_fault_distance_m"], abs=1e-4)


def test_summary_rates_are_the_counts_of_the_rows_with_intervals(evaluated):
    out, _ = evaluated
    rows = rows_of(out)
    families = json.loads((out / "summary.json").read_text())["families"]
    assert set(families) == {r["family"] for r in rows}
    for family, s in families.items():
        mine = [r for r in rows if r["family"] == family]
        assert s["n"] == len(mine)
        assert s["rates"]["clean_success"]["k"] == sum(r["clean_success"] == "yes" for r in mine)
        assert s["rates"]["timeout"]["k"] == sum(r["outcome"] == "timeout" for r in mine)
        k, n = s["rates"]["arrived"]["k"], s["n"]
        assert s["rates"]["arrived"]["interval_95"] == pytest.approx(list(evaluate.wilson_interval(k, n)))


def test_the_gallery_holds_exactly_the_runs_that_were_not_clean(evaluated):
    out, _ = evaluated
    failed = {r["file"] for r in rows_of(out) if r["clean_success"] == "no"}
    pictures = {p.name for p in (out / "gallery").glob("*.png")}
    assert pictures == {f.removesuffix(".yaml").replace("/", "__") + ".png" for f in failed}
    assert (out / "gallery" / "hand__short.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    report = (out / "report.md").read_text()
    assert "![short](gallery/hand__short.png)" in report and "Wilson score" in report
    assert "## hand" in report and "| clean success |" in report


@pytest.fixture(scope="module")
def failing_suite(tmp_path_factory):
    """Two families of worlds that all run out of time (2 s), files named against the
    order of the worlds' names: hand c, a, b and more e, f, d (file0, file1, file2)."""
    root = tmp_path_factory.mktemp("failing")
    text = (EXAMPLES / "navigation.yaml").read_text().replace("time_limit_s: 90", "time_limit_s: 2")
    for folder, names in (("hand", "cab"), ("more", "efd")):
        (root / folder).mkdir()
        for k, name in enumerate(names):
            (root / folder / f"file{k}.yaml").write_text(text.replace("name: navigation", f"name: {name}"))
    return root


def test_the_gallery_draws_the_first_n_failures_of_each_family_by_name(failing_suite, tmp_path):
    result = CliRunner().invoke(app, ["evaluate", str(failing_suite), "-o", str(tmp_path / "out"), "--gallery", "2"])
    assert result.exit_code == 0, result.output
    pictures = sorted(p.name for p in (tmp_path / "out" / "gallery").glob("*.png"))
    assert pictures == ["hand__file1.png", "hand__file2.png", "more__file0.png", "more__file2.png"]  # a b; d e
    report = (tmp_path / "out" / "report.md").read_text()
    assert report.count("Panels of 2 of them.") == 2
    assert all(f"- **{name}** (—): timeout" in report for name in "abcdef")  # every failure still listed
    assert "4 failures' panels" in result.output
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["conditions"]["gallery"] == 2


def test_gallery_zero_draws_nothing_and_a_negative_one_is_refused(failing_suite, tmp_path):
    result = CliRunner().invoke(app, ["evaluate", str(failing_suite), "-o", str(tmp_path / "out"), "--gallery", "0"])
    assert result.exit_code == 0, result.output
    assert not (tmp_path / "out" / "gallery").exists() and "panels" not in result.output
    assert "- **a** (—): timeout" in (tmp_path / "out" / "report.md").read_text()
    refused = CliRunner().invoke(app, ["evaluate", str(failing_suite), "-o", str(tmp_path / "other"), "--gallery", "-1"])
    assert refused.exit_code == 2 and "--gallery" in refused.output
    assert not (tmp_path / "other").exists()


def test_the_gallery_choice_is_by_family_then_name_whatever_the_order():
    candidates = [("x", "b", "1"), ("y", "z", "2"), ("x", "a", "3"), ("x", "a", "0"), ("y", "c", "4")]
    assert evaluate.gallery_choice(candidates, 2) == [1, 2, 3, 4]  # in the order given
    assert evaluate.gallery_choice(candidates, 1) == [3, 4]
    assert evaluate.gallery_choice(candidates, None) == [0, 1, 2, 3, 4]
    assert evaluate.gallery_choice(candidates, 0) == []


def test_the_tables_are_printed_without_a_bar_off_a_terminal(evaluated):
    _, output = evaluated
    assert "| arrived | 1/2 | 50 % |" in output          # the 'hand' family
    assert "95 % Wilson score intervals" in output and "evaluating" not in output


def test_evaluate_never_overwrites_without_force(evaluated, suite):
    out, _ = evaluated
    before = (out / "report.md").read_text()
    refused = CliRunner().invoke(app, ["evaluate", str(suite / "hand"), "-o", str(out)])
    assert refused.exit_code == 1 and "exists; not overwriting it" in refused.output
    assert (out / "report.md").read_text() == before


def test_a_broken_world_stops_evaluate_before_anything_runs(tmp_path):
    (tmp_path / "worlds").mkdir()
    text = (EXAMPLES / "navigation.yaml").read_text().replace("width_m: 3.0", "width_m: -3.0")
    (tmp_path / "worlds" / "bad.yaml").write_text(text)
    result = CliRunner().invoke(app, ["evaluate", str(tmp_path / "worlds"), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1 and "bad.yaml:" in result.output and "width_m" in result.output
    assert not (tmp_path / "out").exists()
    assert CliRunner().invoke(app, ["evaluate", str(tmp_path / "nothing")]).exit_code == 1


def test_one_or_two_worker_processes_give_the_same_metrics(suite):
    worlds = evaluate.load_suite(evaluate.find_worlds(suite / "hand"))
    one = evaluate.run_worlds(worlds, jobs=1, panel_when=None)
    two = evaluate.run_worlds(worlds, jobs=2, panel_when=None)
    assert [r.metrics for r in one] == [r.metrics for r in two]
    assert all(r.panel_png is None for r in one)


def test_the_mpc_baseline_can_be_evaluated(suite, tmp_path):
    pytest.importorskip("scipy")
    (tmp_path / "w").mkdir()
    short = (suite / "hand" / "short.yaml").read_text().replace("time_limit_s: 3", "time_limit_s: 1")
    (tmp_path / "w" / "short.yaml").write_text(short)  # 20 MPC steps
    result = CliRunner().invoke(app, ["evaluate", str(tmp_path / "w"), "--controller", "mpc", "-o", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    assert {r["controller"] for r in rows_of(tmp_path / "o")} == {"mpc"}


def test_the_path_is_drawn_as_one_line_per_stretch_in_one_mode():
    from types import SimpleNamespace

    from fuzzy_diag.scenarios.plots import mode_stretches

    steps = [SimpleNamespace(decision=SimpleNamespace(mode=m)) for m in ("nav", "nav", "avoid", "avoid", "avoid", "nav")]
    # the last sample only ends the previous step's segment
    assert mode_stretches(steps) == [(0, 1), (2, 4)]
    assert mode_stretches(steps[:2]) == [(0, 0)] and mode_stretches(steps[:1]) == [] and mode_stretches([]) == []


def test_set_changes_the_controller_of_every_world_as_simulate_would(suite, tmp_path):
    """`evaluate --set rules.ROLE.X=v` runs every world under the changed controller: each row
    is what `simulate --set` with the same item gives (the shipped hierarchy stopping for
    good at the first step when navigation's forward levels are all braking)."""
    items = [f"rules.navigation.constants.P{k}=-0.05" for k in range(1, 7)]
    out = tmp_path / "out"
    args = ["evaluate", str(suite / "hand"), "-o", str(out), "--gallery", "0"]
    result = CliRunner().invoke(app, args + [x for item in items for x in ("--set", item)])
    assert result.exit_code == 0, result.output
    rows = {r["file"]: r for r in rows_of(out)}
    plain = {r["file"]: r for r in rows_of(evaluated_plain(suite, tmp_path))}
    for name, row in rows.items():
        prepared = prepare(suite / "hand" / name, items)
        m = runner.run(prepared.world, hierarchy=prepared.hierarchy).metrics
        assert row["outcome"] == m["outcome"] and int(row["steps"]) == m["steps"]
        assert row["outcome"] != plain[name]["outcome"] or row["steps"] != plain[name]["steps"]   # it did change
    assert "with --set rules.navigation.constants.P1=-0.05" in (out / "report.md").read_text()


def evaluated_plain(suite, tmp_path):
    out = tmp_path / "plain"
    assert CliRunner().invoke(app, ["evaluate", str(suite / "hand"), "-o", str(out), "--gallery", "0"]).exit_code == 0
    return out


def test_a_bad_set_item_is_refused_before_anything_runs(suite, tmp_path):
    for item, words in (("rules.navigation.constants.NOPE=1", "NOPE"), ("colour=3", "unknown key 'colour'"),
                        ("robot.start.x", "PATH=VALUE")):
        out = tmp_path / item.replace("=", "_")
        result = CliRunner().invoke(app, ["evaluate", str(suite / "hand"), "-o", str(out), "--set", item])
        assert result.exit_code != 0 and words in result.output, (item, result.output)
        assert "Traceback" not in result.output and not out.exists()
