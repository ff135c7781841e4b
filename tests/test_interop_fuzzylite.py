"""Cross-check against a peer: our FLL, evaluated by pyfuzzylite, gives our outputs.

Needs the ``interop`` extra (``pip install -e '.[interop]'``); skipped without it.
Takagi–Sugeno outputs agree to 1e-9. Mamdani outputs differ by the two quadratures of
the centroid (fuzzylite: midpoint rule on resolution - 1 cells; fuzzy-diag: trapezoid
rule on resolution points), O(step²): we allow 1e-4 of the output range, and measure
a few 1e-6 on the rule bases at resolution 1001.
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzyspec import interop
from interop_helpers import evaluate_each, random_points
from test_interop_roundtrip import DATA, EXAMPLES, example, rule_base_files, try_export

fl = pytest.importorskip("fuzzylite")

SAMPLES = 3000
MAMDANI_TOLERANCE = 1e-4  # fraction of the output range


def fuzzylite_outputs(fis: fuzzyspec.FuzzySystem, fll: str, points: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    engine = fl.FllImporter().from_string(fll)
    if SCALAR_ONLY_FUNCTIONS.search(fll):
        return _point_by_point(fis, engine, points)
    for name, values in points.items():
        engine.input_variable(name).value = values
    engine.process()
    return {name: np.asarray(engine.output_variable(name).value, dtype=float) for name in fis.output_names}


# pyfuzzylite's Function elements min and max are Python's built-ins (its factory says so: they
# are variadic), which refuse arrays; an FLL that uses them is evaluated one point at a time,
# on the first SCALAR_SAMPLES points (fuzzylite's Function term takes ~10 ms a point).
SCALAR_SAMPLES = 400
SCALAR_ONLY_FUNCTIONS = re.compile(r"\b(min|max)\(")


def _point_by_point(fis, engine, points):
    n = len(next(iter(points.values())))
    out = {name: np.empty(n) for name in fis.output_names}
    for i in range(n):
        for name, values in points.items():
            engine.input_variable(name).value = float(values[i])
        engine.process()
        for name in fis.output_names:
            out[name][i] = np.asarray(engine.output_variable(name).value, dtype=float).item()
    return out


def assert_agrees_with_fuzzylite(fis: fuzzyspec.FuzzySystem, points: dict[str, np.ndarray]) -> dict[str, float]:
    fll = interop.export_text(fis, "fll")
    if SCALAR_ONLY_FUNCTIONS.search(fll):
        points = {name: values[:SCALAR_SAMPLES] for name, values in points.items()}
    ours = fis.evaluate(points)
    theirs = fuzzylite_outputs(fis, fll, points)
    differences = {}
    for name in fis.output_names:
        spec = fis.output_spec(name)
        tolerance = 1e-9 if fis.type == "takagi_sugeno" else MAMDANI_TOLERANCE * (spec.range.max - spec.range.min)
        assert not np.isnan(theirs[name]).any(), f"{name}: fuzzylite returned NaN"
        np.testing.assert_allclose(theirs[name], ours[name], rtol=0, atol=tolerance, err_msg=name)
        differences[name] = float(np.max(np.abs(theirs[name] - ours[name])))
    return differences


@pytest.mark.parametrize("path", rule_base_files(), ids=lambda p: p.stem)
def test_rule_base_in_fuzzylite_gives_our_outputs(path):
    fis = fuzzyspec.load(path)
    if try_export(fis, "fll") is None:
        pytest.skip(f"{path.name} is not exportable to FLL")
    # Inside the ranges (circular inputs already wrapped, as the export asks), and beyond
    # the ends of the others, which both clip.
    points = random_points(fis, SAMPLES, seed=11, margin=0.1)
    print(path.stem, assert_agrees_with_fuzzylite(fis, points))


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_in_fuzzylite_gives_our_outputs(name):
    fis = example(name)
    print(name, assert_agrees_with_fuzzylite(fis, random_points(fis, SAMPLES, seed=5, margin=0.2)))


@pytest.mark.parametrize("path", sorted(DATA.glob("*.fll")), ids=lambda p: p.stem)
def test_imported_fll_evaluates_as_fuzzylite_evaluates_the_original(path: Path):
    fis = fuzzyspec.loads(interop.import_file(path))
    points = random_points(fis, SAMPLES, seed=13)
    ours = fis.evaluate(points)
    theirs = fuzzylite_outputs(fis, path.read_text(), points)
    for name in fis.output_names:
        spec = fis.output_spec(name)
        tolerance = 1e-9 if fis.type == "takagi_sugeno" else MAMDANI_TOLERANCE * (spec.range.max - spec.range.min)
        np.testing.assert_allclose(theirs[name], ours[name], rtol=0, atol=tolerance, err_msg=name)


def test_hold_is_fuzzylites_lock_previous():
    text = EXAMPLES["ts_gaussian_weights"].replace("{action: default, value: 2.5}", "{action: hold, value: 2.5}")
    text = text.replace("lo: {shape: gaussian, mean: -2, sigma: 0.7}", "lo: {shape: triangle, a: -3, b: -2.5, c: -2}")
    text = text.replace("ramp: {shape: power, zero: 2, one: 8, exponent: 1}", "ramp: {shape: power, zero: 9, one: 9.5, exponent: 1}")
    fis = fuzzyspec.loads(textwrap.dedent(text), "hold.yaml")
    engine = fl.FllImporter().from_string(interop.export_text(fis, "fll"))
    points = random_points(fis, 400, seed=17)
    ours = evaluate_each(fis, points)["z"]
    theirs = []
    for k in range(400):  # one point at a time, as a controller steps
        for name, values in points.items():
            engine.input_variable(name).value = float(values[k])
        engine.process()
        theirs.append(float(np.ravel(engine.output_variable("z").value)[0]))
    held = np.sum(np.diff(ours) == 0)
    assert held > 0, "the example should have points where no rule fires"
    np.testing.assert_allclose(theirs, ours, rtol=0, atol=1e-9)
