"""The hostile rule-file corpus (tests/hostile/rule_files/manifest.yaml), run as a user runs it.

Each case goes through the installed ``fuzzy-diag`` in a subprocess, under a 1 GiB limit on
its address space and a timeout, from a folder that holds only the case's file: it must exit
1 with a message naming the file and the line, print no traceback, and leave every file as it
was (nothing written, nothing changed). The limits themselves are in fuzzyspec/limits.py and
docs/rule-files.md ("Limits").
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

CORPUS = Path(__file__).parent / "hostile" / "rule_files"
CASES = yaml.safe_load((CORPUS / "manifest.yaml").read_text(encoding="utf-8"))
MEMORY_LIMIT = 1 << 30     # bytes of address space
TIMEOUT_S = 120            # a bound on a hang, not a speed test (a case takes about a second)


def _ts_header(terms: str) -> str:
    return ("schema_version: 1\nname: big\ntype: takagi_sugeno\ninputs:\n  c:\n    range: {min: 0, max: 1}\n"
            f"    terms:\n{terms}  r:\n    range: {{min: 0, max: 1}}\n    terms: {{t: {{shape: constant, level: 1}}}}\n"
            "outputs:\n  y: {}\n")


def too_big() -> tuple[str, int]:
    return "schema_version: 1\n" + "#" * (3 << 20) + "\n", 2


def too_many_values() -> tuple[str, int]:
    return "schema_version: 1\nname: [" + "1, " * 250_000 + "]\n", 2


def too_many_terms() -> tuple[str, int]:
    terms = "".join(f"      t{k}: {{shape: constant, level: 1}}\n" for k in range(101))
    return _ts_header(terms) + "rules:\n  - {if: {c: t0}, then: {y: 1}}\n", 8


def too_many_rules() -> tuple[str, int]:
    """Six tables of 100 × 100 cells: the sixth brings the file past 50,000 rules."""
    columns = [f"t{k}" for k in range(100)]
    text = _ts_header("".join(f"      {c}: {{shape: constant, level: 1}}\n" for c in columns)) + "tables:\n"
    row = "      - {when: {r: t}, cells: {" + ", ".join(f"{c}: 1" for c in columns) + "}}\n"
    line = 0
    for t in range(6):
        if t == 5:
            line = text.count("\n") + 1
        text += f"  - name: T{t}\n    output: y\n    columns: {{input: c, terms: [{', '.join(columns)}]}}\n    rows:\n" + row * 100
    return text, line


GENERATORS = {f.__name__: f for f in (too_big, too_many_values, too_many_terms, too_many_rules)}


def _limited() -> None:  # in the child, before exec
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def _snapshot(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


def _cli() -> str:
    exe = shutil.which("fuzzy-diag", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("the fuzzy-diag console script is not installed next to this Python")
    return exe


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['file']}-{c['command']}{'-explain' if '--explain' in c.get('args', []) else ''}")
def test_hostile_rule_file_is_refused_with_its_place(case, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    target = work / case["file"]
    line = case["line"]
    if "generated" in case:
        text, line = GENERATORS[case["generated"]]()
        target.write_text(text, encoding="utf-8")
    else:
        shutil.copyfile(CORPUS / case["file"], target)
    before, corpus_before = _snapshot(work), _snapshot(CORPUS)
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    done = subprocess.run([_cli(), case["command"], case["file"], *case.get("args", [])], cwd=work, env=env,
                          capture_output=True, text=True, timeout=TIMEOUT_S, preexec_fn=_limited)
    output = done.stdout + done.stderr
    assert done.returncode == 1, output
    assert "Traceback" not in output and "MemoryError" not in output and "RecursionError" not in output
    assert case["expect"] in done.stderr, done.stderr
    place = re.escape(case["file"]) + (rf":{line}(:\d+)?\b" if line is not None else r"\b")
    assert re.search(place, done.stderr), done.stderr
    assert len(done.stderr) < 2000, "a refusal is a line or two, not the hostile text quoted back"
    assert _snapshot(work) == before and _snapshot(CORPUS) == corpus_before


# -- the numeric bugs of issue 11, one test each (each failed before the fix) -------------
import numpy as np  # noqa: E402

import fuzzyspec  # noqa: E402
from fuzzyspec import EvaluationError, SpecError  # noqa: E402

MAMDANI = """schema_version: 1
name: m
type: mamdani
on_no_rule_fired: {{action: default, value: 0}}
inputs:
  x: {{range: {{min: 0, max: 1}}, terms: {{always: {{shape: constant, level: {level}}}}}}}
outputs:
  y:
    range: {{min: -10, max: 10}}
    defuzzifier: {{method: {method}{exact}}}
    terms: {{t: {term}}}
rules:
  - {{if: {{x: always}}, then: {{y: t}}}}
"""


@pytest.mark.parametrize("method, expected", [("mean_of_maximum", 4.0), ("smallest_of_maximum", 2.02), ("largest_of_maximum", 5.98)])
def test_maximum_of_a_set_fired_at_1e_15_is_its_plateau_not_the_range(method, expected):
    # min(1e-15, triangle(2, 4, 6)) is 1e-15 on (2, 6): on the 1001-point grid of [-10, 10]
    # the maximum runs from 2.02 to 5.98 (μ(2) = 0), whatever the level.
    fis = fuzzyspec.loads(MAMDANI.format(level="1.0e-15", method=method, exact="", term="{shape: triangle, a: 2, b: 4, c: 6}"))
    assert fis.evaluate({"x": 0.5})["y"] == pytest.approx(expected, abs=1e-9)
    assert fis.evaluate({"x": np.array([0.5])})["y"][0] == pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize("at", [0.0, 3.0])
def test_exact_centroid_of_a_zero_width_term_is_where_the_grid_puts_it(at):
    term = f"{{shape: triangle, a: {at}, b: {at}, c: {at}}}"
    exact = fuzzyspec.loads(MAMDANI.format(level=1, method="centroid", exact=", exact: true", term=term))
    grid = fuzzyspec.loads(MAMDANI.format(level=1, method="centroid", exact="", term=term))
    assert grid.evaluate({"x": 0.5})["y"] == at          # the spike is a grid point
    assert exact.evaluate({"x": 0.5})["y"] == at         # not the no-rule-fired default (0 at 3.0)
    assert exact.evaluate({"x": np.array([0.5, 0.2])})["y"].tolist() == [at, at]


TS = """schema_version: 1
name: t
type: takagi_sugeno
on_no_rule_fired: {{action: default, value: 0}}
inputs:
  x: {{range: {{min: -1, max: 1}}, terms: {{neg: {{shape: triangle, a: -2, b: -1, c: 0}}, pos: {{shape: triangle, a: 0, b: 1, c: 2}}}}}}
  p: {{range: {{min: -1, max: 1}}, terms: {{all: {{shape: constant, level: 1}}}}}}
outputs:
  y: {{}}
rules:
  - {{if: {{x: neg, p: all}}, then: {{y: -5}}}}
  - {{if: {{x: pos, p: all}}, then: {{y: {second}}}}}
"""


def test_a_rule_that_does_not_fire_contributes_nothing_even_where_its_consequent_is_not_finite():
    fis = fuzzyspec.loads(TS.format(second="'wrap(x, p)'"))   # p = 0: NaN, but rule 2 has strength 0 at x = -1
    assert fis.evaluate({"x": -1.0, "p": 0.0}) == {"y": -5.0}
    assert fis.evaluate({"x": np.array([-1.0]), "p": np.array([0.0])})["y"].tolist() == [-5.0]
    assert fis.explain({"x": -1.0, "p": 0.0}).outputs["y"].value == -5.0


@pytest.mark.parametrize("route", ["scalar", "batch", "reference", "explain"])
def test_a_rule_that_fires_with_a_nan_consequent_is_an_error_naming_it(route):
    fis = fuzzyspec.loads(TS.format(second="'wrap(x, p)'"), "t.yaml")
    point = {"x": 0.5, "p": 0.0}
    call = {"scalar": lambda: fis.evaluate(point), "batch": lambda: fis.evaluate({k: np.array([v]) for k, v in point.items()}),
            "reference": lambda: fis.evaluate_reference(point), "explain": lambda: fis.explain(point)}[route]
    with pytest.raises(EvaluationError, match=r"rule rules\[2\] \(t\.yaml:12:5\) fires and gives 'y' = nan"):
        call()


def test_an_infinite_circular_input_is_an_error_not_the_default():
    fis = fuzzyspec.loads(TS.format(second="5").replace("x: {range: {min: -1, max: 1}, terms", "x: {range: {min: -1, max: 1}, circular: {period: 2}, terms"))
    for value in (float("inf"), np.array([0.0, -float("inf")])):
        with pytest.raises(EvaluationError, match="a circular input needs a finite angle"):
            fis.evaluate({"x": value, "p": 0.0 if np.ndim(value) == 0 else np.zeros(2)})


def test_a_set_value_nested_100000_deep_is_refused_with_its_place():
    from fuzzy_diag.scenarios.overrides import parse_override

    with pytest.raises(SpecError, match=r"--set a\.b=\[\[.*at most 10,000"):  # too long to be read at all
        parse_override("a.b=" + "[" * 100_000 + "]" * 100_000)
    with pytest.raises(SpecError, match=r"--set a\.b=\[\[.*:1:65: nested more than 64"):  # the place of the 65th level
        parse_override("a.b=" + "[" * 1_000 + "]" * 1_000)


def test_an_alias_bomb_is_refused_before_it_expands():
    import time

    text = (CORPUS / "alias_bomb.yaml").read_text(encoding="utf-8")
    start = time.process_time()
    with pytest.raises(SpecError, match="more than 200,000 values"):
        fuzzyspec.parse_document(text, "bomb.yaml")
    assert time.process_time() - start < 5.0  # a bound on a hang (it takes milliseconds), not a speed test


def test_fll_wrapped_corners_are_where_the_engine_reads_them():
    """The corner of a wrapped piece is the first float at which the engine's reading
    fl(x − period) reaches the corner; the plain shift fl(c + period) is a few units in
    the last place above it here, so the exported piece would stay non-zero a little past
    where the engine's is already 0 (and the reverse at other corners)."""
    from fuzzyspec.interop.common import wrapped_piece
    from fuzzyspec.scalar_path import wrap_input
    from fuzzyspec.terms import Triangle

    lo, period = -50.0, 100.0
    term = Triangle(a=-99.0, b=-96.0, c=-93.28178779437994)   # reaches below lo: a piece moved up by one period
    piece = wrapped_piece(term, period, lo, period)

    def reading(x: float) -> float:    # the engine: x in [lo, lo + period) read as itself, the piece at x − period
        return wrap_input(x, lo, period) - period

    c = piece.c
    assert reading(c) >= term.c > reading(float(np.nextafter(c, -np.inf)))
    assert c < term.c + period         # the plain shift: a few floats later
    assert term.mu(reading(term.c + period)) == 0.0 < term.mu(reading(float(np.nextafter(c, -np.inf))))
