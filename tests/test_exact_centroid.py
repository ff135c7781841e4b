"""The exact centroid against a 100,001-point numerical integral, and where it is refused."""

from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzyspec import SpecError
from fuzzyspec.exact_centroid import ExactCentroid
from fuzzyspec.grid_centroid import GridCentroid

from conftest import line_of

MAMDANI = """\
schema_version: 1
name: exact
type: mamdani
operators: {implication: IMPLICATION}
on_no_rule_fired: {action: default, value: 0.5}
inputs:
  a: {range: {min: 0, max: 1}, terms: {lo: {shape: left_shoulder, a: 0.2, b: 0.8}, hi: {shape: right_shoulder, a: 0.2, b: 0.8}}}
  b: {range: {min: 0, max: 1}, terms: {lo: {shape: left_shoulder, a: 0.1, b: 0.9}, hi: {shape: right_shoulder, a: 0.1, b: 0.9}}}
outputs:
  y:
    range: {min: -1, max: 2}
    terms:
      Low: {shape: triangle, a: -1, b: -1, c: 0.4}
      Mid: {shape: trapezoid, a: -0.2, b: 0.3, c: 0.6, d: 1.1}
      High: {shape: triangle, a: 0.5, b: 1.2, c: 1.4}
      Top: {shape: right_shoulder, a: 1.0, b: 1.8}
      Spike: {shape: triangle, a: 0.7, b: 0.72, c: 0.75}
    defuzzifier: {method: centroid, exact: true}
rules:
  - {if: {a: lo, b: lo}, then: {y: Low}}
  - {if: {a: lo, b: hi}, then: {y: Mid}}
  - {if: {a: hi, b: lo}, then: {y: High}}
  - {if: {a: hi, b: hi}, then: {y: Top}}
  - {if: {a: hi}, then: {y: Spike}, weight: 0.7}
"""

FINE = 100_001


def numerical_centroid(fis, point, points=FINE):
    """Trapezoid rule on 100,001 points of the aggregated set, built by hand."""
    spec = fis.spec.outputs["y"]
    y = np.linspace(spec.range.min, spec.range.max, points)
    strengths = fis._strengths({k: np.asarray(v, dtype=float) for k, v in point.items()})
    aggregated = np.zeros(points)
    for k, rule in enumerate(fis.rules):
        mu = spec.terms[rule.consequents["y"]].membership(y)
        level = float(strengths[k])
        clipped = np.minimum(level, mu) if fis.spec.operators.implication == "min" else level * mu
        aggregated = np.maximum(aggregated, clipped)
    w = np.ones(points)
    w[0] = w[-1] = 0.5
    return float((w * aggregated * y).sum() / (w * aggregated).sum())


@pytest.mark.parametrize("implication", ["min", "product"])
def test_exact_centroid_matches_a_fine_numerical_integral(implication):
    fis = fuzzyspec.loads(MAMDANI.replace("IMPLICATION", implication))
    rng = np.random.default_rng(11)
    points = [{"a": float(a), "b": float(b)} for a, b in rng.uniform(0, 1, (40, 2))]
    points += [{"a": 0.0, "b": 0.0}, {"a": 1.0, "b": 1.0}, {"a": 0.5, "b": 0.5}, {"a": 0.2, "b": 0.9}]
    batch = fis.evaluate({"a": np.array([p["a"] for p in points]), "b": np.array([p["b"] for p in points])})["y"]
    for i, point in enumerate(points):
        expected = numerical_centroid(fis, point)
        assert fis.evaluate(point)["y"] == pytest.approx(expected, abs=1e-6)
        assert batch[i] == pytest.approx(fis.evaluate(point)["y"], abs=1e-12)
        assert fis.evaluate_reference(point)["y"] == pytest.approx(fis.evaluate(point)["y"], abs=1e-12)


def test_a_vertical_side_inside_the_range_is_integrated_exactly():
    # The grid's error at a jump falls only with the first power of the step: 100,001
    # points are off by ~2e-6 here, 4,000,001 points agree to 1e-7.
    fis = fuzzyspec.loads(MAMDANI.replace("IMPLICATION", "min").replace("a: 0.7, b: 0.72, c: 0.75", "a: 0.7, b: 0.7, c: 0.75"))
    point = {"a": 0.9483284532917751, "b": 0.6218835927963828}
    assert fis.evaluate(point)["y"] == pytest.approx(numerical_centroid(fis, point, 4_000_001), abs=1e-7)


def test_exact_centroid_on_the_paper_necessity_file():
    text = (Path(__file__).parent.parent / "rulebases" / "necessity.yaml").read_text(encoding="utf-8")
    exact = fuzzyspec.loads(text.replace("defuzzifier: {method: centroid, resolution: 1001}",
                                         "defuzzifier: {method: centroid, exact: true}"))
    fine = fuzzyspec.loads(text.replace("resolution: 1001", f"resolution: {FINE}"))
    rng = np.random.default_rng(3)
    x = {"breached": rng.uniform(0, 1.5, 300), "trend": rng.uniform(-180, 180, 300), "block": rng.uniform(-180, 180, 300)}
    assert np.max(np.abs(exact.evaluate(x)["necessity"] - fine.evaluate_reference(x)["necessity"])) < 1e-6


def test_exact_centroid_of_nothing_is_no_rule_fired():
    fis = fuzzyspec.loads(MAMDANI.replace("IMPLICATION", "min"))
    centroid = ExactCentroid(fis.spec.outputs["y"].terms, -1.0, 2.0, "min")
    assert np.isnan(centroid.scalar([0.0] * 5))
    assert np.isnan(centroid.batch(np.zeros((5, 3)))).all()


def test_grid_centroid_equals_the_trapezoid_rule_on_the_grid():
    fis = fuzzyspec.loads(MAMDANI.replace("IMPLICATION", "min").replace("exact: true", "resolution: 301"))
    spec = fis.spec.outputs["y"]
    y = np.linspace(-1, 2, 301)
    mu = np.stack([t.membership(y) for t in spec.terms.values()])
    grid = GridCentroid(y, mu)
    rng = np.random.default_rng(4)
    alpha = rng.uniform(0, 1, (5, 200)) * (rng.uniform(size=(5, 200)) < 0.7)
    batch = grid.batch(alpha)
    w = np.ones(301)
    w[0] = w[-1] = 0.5
    for i in range(200):
        f = np.minimum(alpha[:, i, None], mu).max(axis=0)
        expected = (w * f * y).sum() / (w * f).sum() if f.any() else np.nan
        assert grid.scalar(list(alpha[:, i])) == pytest.approx(expected, abs=1e-12, nan_ok=True)
        assert batch[i] == grid.scalar(list(alpha[:, i])) or (np.isnan(batch[i]) and np.isnan(expected))


def test_exact_centroid_is_refused_for_a_curved_term_with_its_line():
    text = MAMDANI.replace("IMPLICATION", "min").replace(
        "Top: {shape: right_shoulder, a: 1.0, b: 1.8}", "Top: {shape: gaussian, mean: 1.5, sigma: 0.2}")
    with pytest.raises(SpecError) as err:
        fuzzyspec.loads(text, "exact.yaml")
    assert f"exact.yaml:{line_of(text, 'Top:')}:" in str(err.value)
    assert "not piecewise linear" in str(err.value)


def test_exact_centroid_is_refused_with_sum_aggregation_and_other_methods():
    text = MAMDANI.replace("IMPLICATION", "min, aggregation: sum")
    with pytest.raises(SpecError, match="needs 'aggregation: max'") as err:
        fuzzyspec.loads(text, "exact.yaml")
    assert f"exact.yaml:{line_of(text, 'defuzzifier:')}:" in str(err.value)
    text = MAMDANI.replace("IMPLICATION", "min").replace("method: centroid, exact: true", "method: bisector, exact: true")
    with pytest.raises(SpecError, match="only available for method 'centroid'"):
        fuzzyspec.loads(text, "exact.yaml")


def test_explain_samples_an_exact_output_for_display():
    fis = fuzzyspec.loads(MAMDANI.replace("IMPLICATION", "min"))
    out = fis.explain({"a": 0.3, "b": 0.6}).outputs["y"]
    assert out.universe.shape == out.aggregated.shape == (1001,)
    assert out.value == pytest.approx(fis.evaluate({"a": 0.3, "b": 0.6})["y"], abs=1e-12)
