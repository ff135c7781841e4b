"""``fuzzy-diag tune``: the tune file, the parameter space, supervised fits and closed-loop tunes.

Budgets are tiny (a few worlds, a few generations): what is tested is that the machinery
finds what is there to find, refuses what is wrong with the line, and resumes exactly.
"""

from __future__ import annotations

import csv
import json
import textwrap
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import fuzzyspec
from fuzzy_diag.cli.main import app
from fuzzy_diag.scenarios.tuning import supervised, tuner
from fuzzy_diag.scenarios.tuning.backend import ProcessBackend, run_controller
from fuzzy_diag.scenarios.tuning.objective import Record, score
from fuzzy_diag.scenarios.tuning.run import tune_hierarchy
from fuzzy_diag.scenarios.tuning.tune_file import ObjectiveSpec, TermSpec
from fuzzyspec.errors import SpecError

pytest.importorskip("cma")

NAVIGATION_WORLD = Path(__file__).parent.parent / "scenarios" / "examples" / "navigation.yaml"

# A 3 × 3 zero-order T–S table over x and y, every cell a named level.
TOY_RULES = textwrap.dedent("""\
    schema_version: 1
    name: toy
    type: takagi_sugeno
    constants:
      C00: {value: 0.0, unit: "1", note: corner}
      C01: {value: 0.0, unit: "1"}
      C02: {value: 0.0, unit: "1"}
      C10: {value: 0.0, unit: "1"}
      C11: {value: 0.0, unit: "1"}
      C12: {value: 0.0, unit: "1"}
      C20: {value: 0.0, unit: "1"}
      C21: {value: 0.0, unit: "1"}
      C22: 0.0
      MID: {value: 0.5, unit: "1", note: where x is Medium}
    inputs:
      x:
        range: {min: 0, max: 1}
        terms:
          L: {shape: left_shoulder, a: 0, b: MID}
          M: {shape: triangle, a: 0, b: MID, c: 1}
          H: {shape: right_shoulder, a: MID, b: 1}
      y:
        range: {min: 0, max: 1}
        terms:
          L: {shape: left_shoulder, a: 0, b: 0.5}
          M: {shape: triangle, a: 0, b: 0.5, c: 1}
          H: {shape: right_shoulder, a: 0.5, b: 1}
    outputs:
      z: {range: {min: -10, max: 10}}
    tables:
      - name: T
        output: z
        columns: {input: x, terms: [L, M, H]}
        rows:
          - when: {y: L}
            cells: {L: C00, M: C01, H: C02}
          - when: {y: M}
            cells: {L: C10, M: C11, H: C12}
          - when: {y: H}
            cells: {L: C20, M: C21, H: C22}
    """)
TRUE_LEVELS = {"C00": -3.0, "C01": 1.25, "C02": 4.0, "C10": 0.5, "C11": -2.0, "C12": 2.5, "C20": 3.0, "C21": 0.75, "C22": -1.5}


def write_toy(tmp_path: Path, levels: dict[str, float], mid: float = 0.5, rows: int = 200) -> None:
    """toy.yaml (every level 0, MID 0.5) and table.csv: z from the same table with ``levels`` and ``mid``."""
    (tmp_path / "toy.yaml").write_text(TOY_RULES, encoding="utf-8")
    truth = supervised.compile_with(fuzzyspec.parse_document(TOY_RULES, "truth"),
                                    [f"constants.{k}={v}" for k, v in levels.items()] + [f"constants.MID={mid}"])
    rng = np.random.default_rng(7)
    x, y = rng.uniform(0, 1, rows), rng.uniform(0, 1, rows)
    z = truth.evaluate({"x": x, "y": y})["z"]
    with (tmp_path / "table.csv").open("w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(["x", "y", "z"])
        writer.writerows(zip(x, y, z))


def supervised_tune(tmp_path: Path, parameters: str, optimiser: str | None = "{generations: 1, population: 4, seed: 0}") -> Path:
    path = tmp_path / "fit.yaml"
    path.write_text("schema_version: 1\nname: fit\nrule_file: toy.yaml\ndata: table.csv\nparameters:\n"
                    + textwrap.indent(parameters, "  ") + (f"optimiser: {optimiser}\n" if optimiser else ""),
                    encoding="utf-8")
    return path


def test_supervised_recovers_known_levels_to_1e_6(tmp_path):
    write_toy(tmp_path, TRUE_LEVELS)
    path = supervised_tune(tmp_path, "- {constants: all, relative: 0.5, exclude: [MID]}\n"
                                     + "".join(f"- {{constant: {k}, min: -5, max: 5}}\n" for k in TRUE_LEVELS))
    # 'constants: all' skips the zero constants (relative bounds of 0 are empty): the named ones tune them
    setup = supervised.prepare(path)
    assert sorted(setup.space.names) == sorted(TRUE_LEVELS)
    result = supervised.tune_rule_file(setup, tmp_path / "out")
    for name, value in TRUE_LEVELS.items():
        assert abs(result.written[name] - value) < 1e-6, name
    tuned = fuzzyspec.load(tmp_path / "out" / "toy.yaml")      # the written copy loads and carries them
    assert tuned.constants["C11"] == pytest.approx(-2.0, abs=1e-6)
    assert result.error < 1e-9
    text = (tmp_path / "out" / "toy.yaml").read_text(encoding="utf-8")
    assert "corner; tuned from 0 to" in text            # an existing note gains the words
    assert "C22: {value: " in text and "tuned from 0 to" in text.split("C22:")[1].splitlines()[0]
    assert (tmp_path / "toy.yaml").read_text(encoding="utf-8") == TOY_RULES   # the input is untouched


def test_supervised_breakpoint_found_by_the_optimiser(tmp_path):
    write_toy(tmp_path, TRUE_LEVELS, mid=0.35)
    levels = "".join(f"- {{constant: {k}, min: -5, max: 5}}\n" for k in TRUE_LEVELS)
    path = supervised_tune(tmp_path, levels + "- {constant: MID, min: 0.2, max: 0.8}\n",
                           "{method: cma_es, generations: 12, population: 6, seed: 3}")
    result = supervised.tune_rule_file(supervised.prepare(path), tmp_path / "out")
    assert result.start_error > 0.05                 # the start (MID 0.5, levels 0) is far off
    assert result.written["MID"] == pytest.approx(0.35, abs=0.01)
    assert result.error < 0.01 * result.start_error


# -- refusals with file:line -------------------------------------------------------------------
CLOSED = textwrap.dedent("""\
    schema_version: 1
    name: bad
    hierarchy: builtin:diagnostic_robot
    parameters:
      - {file: navigation, constant: L3, min: 10, max: 20}
    train: {scenarios: [WORLD]}
    validation: {generated: [{family: navigation, seed: 4000, n: 1}]}
    objective:
      terms:
        - {metric: final_distance, weight: 1}
    optimiser: {generations: 1, population: 2, seed: 0}
    """).replace("WORLD", str(NAVIGATION_WORLD))


@pytest.mark.parametrize("change, line, words", [
    (("hierarchy: builtin:diagnostic_robot", "hierarchy: no/such/hierarchy.yaml"), 3, "no such hierarchy file"),
    (("min: 10, max: 20", "min: 20, max: 10"), 5, "reversed or empty bounds"),
    (("metric: final_distance", "metric: final_distanse"), 10, "unknown metric 'final_distanse' (did you mean 'final_distance'?)"),
    (("constant: L3,", "constant: L33,"), 5, "no constant 'L33'"),
    (("file: navigation", "file: navigaton"), 5, "unknown role 'navigaton' (did you mean 'navigation'?)"),
    (("min: 10, max: 20", "min: 16, max: 20"), 5, "navigation.L3 starts at 15, outside its bounds"),
    (("train: {scenarios: [", "train: {scenarios: [missing.yaml, "), 6, "no such scenario file"),
])
def test_a_bad_tune_file_is_refused_with_its_line(tmp_path, change, line, words):
    path = tmp_path / "bad.yaml"
    path.write_text(CLOSED.replace(*change), encoding="utf-8")
    with pytest.raises(SpecError) as caught:
        tuner.prepare(path)
    assert any(p.location.file == str(path) and p.location.line == line and words in p.message
               for p in caught.value.problems), str(caught.value)
    result = CliRunner().invoke(app, ["tune", str(path), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1 and f"{path}:{line}" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "out").exists()


def test_a_breakpoint_written_as_a_constant_is_refused(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(CLOSED.replace("constant: L3, min: 10, max: 20", "term: delta_theta.M.b, min: 30, max: 50"),
                    encoding="utf-8")
    with pytest.raises(SpecError, match=r"bad.yaml:5:.*is the constant 'DT_M': tune the constant instead"):
        tuner.prepare(path)


# -- the parameter space -----------------------------------------------------------------------
def test_orderings_are_derived_from_the_terms_and_repaired(tmp_path):
    path = tmp_path / "t.yaml"
    path.write_text(CLOSED.replace("- {file: navigation, constant: L3, min: 10, max: 20}",
                                   "- {file: navigation, constant: D_N, min: 0.01, max: 0.6}\n"
                                   "  - {file: navigation, constant: D_M, min: 0.2, max: 0.8}"), encoding="utf-8")
    space = tuner.prepare(path).space
    reasons = {c.reason for c in space.constraints}
    assert "navigation.d_boundary.M: a ≤ b" in reasons          # D_N ≤ D_M, from the triangle M
    assert "navigation.d_boundary.M: b ≤ c" in reasons          # D_M ≤ D_F (a fixed 0.65)
    crossed = np.array([0.5, 0.3])                               # D_N above D_M: would not load
    assert space.violations(crossed)
    repaired, ordered = space.repair(crossed)
    assert ordered and not space.violations(repaired)
    assert repaired[0] <= repaired[1] <= 0.65
    assert space.penalty(crossed, repaired) > 0
    assert space.penalty(repaired, space.repair(repaired)[0]) == 0


def test_collisions_come_first_whatever_the_terms():
    spec = ObjectiveSpec(collisions={"collision": 1.0}, terms=[TermSpec(metric="not_clean", weight=3.0),
                                                               TermSpec(metric="final_distance", weight=2.0)])
    good = Record("arrived", True, False, False, 0.1, 0.2, None, 30.0, 120.0, 2, 0.0)
    far = Record("stalled", False, False, False, 5.0, 0.2, None, 120.0, 120.0, 2, 0.0)
    crash = Record("collision", False, True, False, 0.0, 0.0, None, 10.0, 120.0, 0, 0.0)
    # 1 contact in 50 worlds, every other run perfect, against no contact and every run a failure
    one_contact = score([crash] + [good] * 49, spec)
    none_but_all_bad = score([far] * 50, spec)
    assert none_but_all_bad.objective < one_contact.objective
    assert none_but_all_bad.terms == pytest.approx(5.0) and one_contact.contacts == 1


# -- closed loop -------------------------------------------------------------------------------
def closed_tune(tmp_path: Path, parameters: str, optimiser: str,
                objective: str = "- {metric: final_distance, weight: 1, cap_m: 1.0}") -> Path:
    path = tmp_path / "tune.yaml"
    path.write_text("schema_version: 1\nname: toy\nhierarchy: builtin:diagnostic_robot\nparameters:\n"
                    + textwrap.indent(parameters.rstrip() + "\n", "  ")
                    + f"train: {{scenarios: [{NAVIGATION_WORLD}]}}\n"
                    + "validation: {generated: [{family: navigation, seed: 4000, n: 1}]}\n"
                    + "objective:\n  terms:\n" + textwrap.indent(objective.rstrip() + "\n", "    ")
                    + f"optimiser: {optimiser}\n", encoding="utf-8")
    return path


def test_closed_loop_toy_agrees_with_a_grid_search(tmp_path):
    # D_N (where braking toward the boundary begins): a larger one stops farther from the fault
    # but with more room to the equipment; with both terms the optimum lies inside the bounds.
    path = closed_tune(tmp_path, "- {file: navigation, constant: D_N, min: 0.03, max: 0.3}",
                       "{method: cma_es, generations: 5, population: 4, seed: 1, sigma: 0.3}",
                       "- {metric: final_distance, weight: 1, cap_m: 1.0}\n"
                       "- {metric: equipment_clearance, weight: 1, margin_m: 0.15}")
    setup = tuner.prepare(path)
    backend = ProcessBackend(1)
    result = tune_hierarchy(setup, tmp_path / "out", backend)
    world = setup.train[0].world
    grid = np.linspace(0.03, 0.3, 10)
    values = []
    for d_n in grid:
        metrics = run_controller(backend, setup.hierarchy_path, setup.space.items(np.array([d_n])), [world])[0]
        values.append(score([Record.of(metrics, world)], setup.tune.objective).objective)
    best_on_grid = int(np.argmin(values))
    assert 0 < best_on_grid < len(grid) - 1                      # an interior optimum, not a bound
    tuned = score(result.records["tuned/train"], setup.tune.objective).objective
    assert tuned <= values[best_on_grid] + 1e-3
    assert abs(result.written["navigation.D_N"] - grid[best_on_grid]) <= grid[1] - grid[0]
    report = (tmp_path / "out" / "report.md").read_text(encoding="utf-8")
    assert "| navigation.D_N | m |" in report and "held-out" in report


class Interrupt(Exception):
    pass


@pytest.mark.parametrize("method", ["cma_es", "differential_evolution"])
def test_an_interrupted_tune_resumes_to_the_same_result(tmp_path, method):
    parameters = ("- {file: navigation, constant: L3, min: 10, max: 20}\n"
                  "- {file: navigation, constant: D_N, min: 0.05, max: 0.3}")
    path = closed_tune(tmp_path, parameters, f"{{method: {method}, generations: 3, population: 5, seed: 4}}")
    setup = tuner.prepare(path)
    whole = tune_hierarchy(setup, tmp_path / "whole", ProcessBackend(1))

    def stop_after_one(generation):
        if generation.index == 1:
            raise Interrupt
    with pytest.raises(Interrupt):
        tune_hierarchy(setup, tmp_path / "cut", ProcessBackend(1), on_generation=stop_after_one)
    saved = json.loads((tmp_path / "cut" / "checkpoint.json").read_text())
    assert len(saved["generations"]) == 2 and not (tmp_path / "cut" / "report.md").exists()
    simulated = []
    resumed = tune_hierarchy(setup, tmp_path / "cut", ProcessBackend(1), on_generation=lambda g: simulated.append(g.evaluated))
    assert simulated[:2] == [0, 0]                     # start and generation 1 come from the checkpoint
    assert sum(simulated) > 0
    np.testing.assert_array_equal(resumed.values, whole.values)
    for name in ("navigation.yaml", "diagnostic_robot.yaml"):
        assert (tmp_path / "cut" / "rules" / name).read_bytes() == (tmp_path / "whole" / "rules" / name).read_bytes()
    assert json.loads((tmp_path / "cut" / "summary.json").read_text())["scores"] == \
        json.loads((tmp_path / "whole" / "summary.json").read_text())["scores"]


def test_the_cli_writes_copies_and_refuses_to_overwrite(tmp_path):
    path = closed_tune(tmp_path, "- {file: navigation, constant: L3, min: 10, max: 20}",
                       "{generations: 1, population: 3, seed: 0}")
    out = tmp_path / "out"
    first = CliRunner().invoke(app, ["tune", str(path), "-o", str(out), "-q", "--jobs", "2"])
    assert first.exit_code == 0, first.output
    tuned = out / "rules" / "diagnostic_robot.yaml"
    assert "tuned hierarchy" in first.output and tuned.is_file()
    for name in ("report.md", "convergence.png", "summary.json", "progress.csv", "results.csv", "checkpoint.json"):
        assert (out / name).is_file(), name
    again = CliRunner().invoke(app, ["tune", str(path), "-o", str(out), "-q"])
    assert again.exit_code == 1 and "exists; not overwriting it" in again.output
    assert CliRunner().invoke(app, ["tune", str(path), "-o", str(out), "-q", "--force"]).exit_code == 0
    assert CliRunner().invoke(app, ["validate", str(tuned)]).exit_code == 0


def test_the_shipped_tune_file_is_found_and_valid():
    path = tuner.resolve_tune_path("builtin:diagnostic_robot")
    setup = tuner.prepare(path)
    assert len(setup.space.parameters) > 10 and "hierarchy.switching.avoid_threshold" in setup.space.names
    seeds = {w.world.spec.generated.seed for w in setup.train + setup.validation if w.world.spec.generated}
    assert seeds and all(2000 <= s <= 4999 for s in seeds)   # seeds from 5000 are kept for final reports
    with pytest.raises(SpecError, match="no built-in tune file 'diagnostic_robo'"):
        tuner.resolve_tune_path("builtin:diagnostic_robo")


def test_a_bad_data_table_is_refused_with_its_cell(tmp_path):
    write_toy(tmp_path, TRUE_LEVELS, rows=5)
    rows = (tmp_path / "table.csv").read_text().splitlines()
    rows[3] = rows[3].replace(rows[3].split(",")[1], "nan", 1)
    (tmp_path / "table.csv").write_text("\n".join(rows) + "\n")
    path = supervised_tune(tmp_path, "- {constant: C11, min: -5, max: 5}\n")
    result = CliRunner().invoke(app, ["tune", str(path), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1 and f"{tmp_path / 'table.csv'}:4:2: y: nan is not a finite number" in result.output
    (tmp_path / "table.csv").write_text("x,y,speed\n0.1,0.2,0.3\n")
    result = CliRunner().invoke(app, ["tune", str(path), "-o", str(tmp_path / "out")])
    assert result.exit_code == 1 and ":1:3: 'speed' is neither an input nor an output of toy" in result.output


def test_the_cli_runs_a_supervised_tune(tmp_path):
    write_toy(tmp_path, TRUE_LEVELS)
    path = supervised_tune(tmp_path, "".join(f"- {{constant: {k}, min: -5, max: 5}}\n" for k in TRUE_LEVELS), optimiser=None)
    result = CliRunner().invoke(app, ["tune", str(path), "-o", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output
    assert "fit: normalised RMSE" in result.output
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert sorted(summary["levels_solved_exactly"]) == sorted(TRUE_LEVELS) and summary["optimised"] == []
    assert summary["normalised_rmse"]["tuned"] < 1e-9 < summary["normalised_rmse"]["start"]


def test_a_tune_interrupted_after_writing_its_files_resumes_without_force(tmp_path):
    path = closed_tune(tmp_path, "- {file: navigation, constant: L3, min: 10, max: 20}",
                       "{generations: 1, population: 3, seed: 2}")
    setup = tuner.prepare(path)
    searched = []

    def stop_in_the_closing_runs():
        if len(searched) == setup.tune.optimiser.generations + 1:   # the start and every generation are done
            raise Interrupt
    with pytest.raises(Interrupt):
        tune_hierarchy(setup, tmp_path / "out", ProcessBackend(1), on_generation=searched.append,
                       on_run=stop_in_the_closing_runs)
    assert (tmp_path / "out" / "rules" / "navigation.yaml").is_file() and not (tmp_path / "out" / "report.md").exists()
    resumed = tune_hierarchy(setup, tmp_path / "out", ProcessBackend(1))
    assert (tmp_path / "out" / "report.md").is_file() and resumed.records["tuned/validation"]


def test_a_breakpoint_without_an_optimiser_is_refused(tmp_path):
    write_toy(tmp_path, TRUE_LEVELS, rows=5)
    path = supervised_tune(tmp_path, "- {constant: C11, min: -5, max: 5}\n- {constant: MID, min: 0.2, max: 0.8}\n",
                           optimiser=None)
    with pytest.raises(SpecError, match=r"fit.yaml:6:3: MID are not levels .*give an optimiser"):
        supervised.prepare(path)


def test_rewrite_changes_only_the_numbers_and_says_so():
    from fuzzy_diag.scenarios.tuning.rewrite import Change, rewrite

    text = textwrap.dedent("""\
        constants:
          A:                       # a block mapping
            value: 1.0
            unit: m
          B: {value: 2.0, unit: deg, note: 'quoted: with a colon'}
          C: 3.0                   # bare
        inputs:
          x:
            terms:
              Z: {shape: triangle, a: -30, b: 0, c: 30}   # its comment
        """)
    out = rewrite(text, [Change(("constants", "A"), 1.0, 1.5, "1.5"), Change(("constants", "B"), 2.0, 2.25, "2.25"),
                         Change(("constants", "C"), 3.0, 2.5, "2.5"),
                         Change(("inputs", "x", "terms", "Z", "a"), -30.0, -27.5, "-27.5")], "t")
    data = fuzzyspec.parse_document(out).data
    assert data["constants"]["A"] == {"value": 1.5, "unit": "m", "note": "tuned from 1 to 1.5 (tune t)"}
    assert data["constants"]["B"]["note"] == "quoted: with a colon; tuned from 2 to 2.25 (tune t)"
    assert data["constants"]["C"] == {"value": 2.5, "note": "tuned from 3 to 2.5 (tune t)"}
    assert data["inputs"]["x"]["terms"]["Z"] == {"shape": "triangle", "a": -27.5, "b": 0, "c": 30}
    assert "# a block mapping" in out and "# its comment  # Z.a tuned from -30 to -27.5 (tune t)" in out
    assert out.count("\n") == text.count("\n") + 1          # one line added: A's note


def test_the_batched_backend_gives_the_plain_runner_numbers():
    """Lockstep batches (six worlds or more per candidate) against one world at a time."""
    from fuzzy_diag.scenarios.generate import generate_world
    from fuzzy_diag.scenarios.tuning.backend import BatchBackend, with_controller
    from fuzzyspec import builtins

    hierarchy = builtins.resolve_reference("builtin:diagnostic_robot")
    worlds = [with_controller(generate_world("navigation", 2000, i).world, hierarchy) for i in range(6)]
    tasks = [(w, items) for items in [(), ("rules.navigation.constants.D_N=0.2",)] for w in worlds]
    tasks.append((worlds[0], ("rules.navigation.constants.D_N=0.5",)))   # D_N above D_M: does not load
    batched, plain = BatchBackend(1).run(tasks), ProcessBackend(1).run(tasks)
    assert batched[:-1] == plain[:-1]
    assert batched[0] != batched[6]                                    # the candidates differ
    assert "error" in batched[-1] and "error" in plain[-1]
