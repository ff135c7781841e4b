"""The fast paths (scalar and batch) give the reference evaluator's numbers, and keep
its semantics: no-rule-fired choices, range handling, NaN, operators, weights."""

import math
from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzyspec import EvaluationError
from fuzzyspec.expression_kernels import compile_expression
from fuzzyspec.expressions import _evaluate, parse

RULEBASES = sorted(p for p in (Path(__file__).parent.parent / "rulebases").glob("*.yaml") if not p.name.startswith("diagnostic_robot"))


def random_points(fis, n, seed, spill=0.2):
    """Points over each input's range and a little beyond (circular wrap, clipping)."""
    rng = np.random.default_rng(seed)
    x = {}
    for name in fis.input_names:
        r = fis.spec.inputs[name].range
        span = r.max - r.min
        x[name] = rng.uniform(r.min - spill * span, r.max + spill * span, n)
    for name in fis.signal_names:
        x[name] = rng.uniform(-200.0, 200.0, n)
    return x


def assert_close(a, b, tol):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    assert np.max(np.abs(a - b), initial=0.0) <= tol


@pytest.mark.parametrize("path", RULEBASES, ids=lambda p: p.stem)
def test_every_rule_base_fast_paths_match_the_reference(path):
    fis = fuzzyspec.load(path)
    x = random_points(fis, 400, seed=len(path.stem))
    batch = fis.evaluate(x)
    reference = fis.evaluate_reference(x)
    for name in fis.output_names:
        assert_close(batch[name], reference[name], 1e-12)
    for i in range(0, 400, 7):
        point = {k: float(v[i]) for k, v in x.items()}
        fast = fis.evaluate(point)
        slow = fis.evaluate_reference(point)
        for name in fis.output_names:
            assert isinstance(fast[name], float)
            assert fast[name] == pytest.approx(slow[name], abs=1e-12)
            assert fast[name] == pytest.approx(batch[name][i], abs=1e-12)


OPERATORS = """
schema_version: 1
name: operators
type: takagi_sugeno
operators: {and: AND, or: OR}
on_no_rule_fired: {action: default, value: -1.5}
inputs:
  angle:
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      back_left: {shape: triangle, a: 150, b: 180, c: 210}
      left: {shape: trapezoid, a: 20, b: 60, c: 100, d: 170}
      ahead: {shape: triangle, a: -40, b: 0, c: 40}
      right: {shape: gaussian, mean: -90, sigma: 30}
  d:
    range: {min: 0, max: 2}
    terms:
      near: {shape: left_shoulder, a: 0.3, b: 0.8}
      mid: {shape: power, zero: 0.2, one: 1.6, exponent: 2}
      far: {shape: right_shoulder, a: 1.0, b: 1.5}
signals:
  s: {}
outputs:
  y: {range: {min: -10, max: 10}}
  heading: {circular: {period: 360}}
rules:
  - {if: {angle: [back_left, right], d: near}, then: {y: "sgn(s) * 3", heading: 170}, weight: 0.5}
  - {if: {angle: ahead, d: [near, mid]}, then: {y: "min(s, 4) / 2", heading: -170}}
  - {if: {angle: left}, then: {y: "wrap(s + 90)", heading: 90}, weight: 0.8}
  - {if: {d: far}, then: {y: "side(s) * abs(s) / 30", heading: 0}}
"""


@pytest.mark.parametrize("and_op", ["product", "min"])
@pytest.mark.parametrize("or_op", ["max", "probor"])
def test_operators_weights_or_lists_circular_and_expressions(and_op, or_op):
    fis = fuzzyspec.loads(OPERATORS.replace("AND", and_op).replace("OR", or_op))
    x = random_points(fis, 500, seed=5, spill=0.5)
    batch = fis.evaluate(x)
    reference = fis.evaluate_reference(x)
    for name in fis.output_names:
        assert_close(batch[name], reference[name], 1e-12)
    for i in range(0, 500, 5):
        point = {k: float(v[i]) for k, v in x.items()}
        fast = fis.evaluate(point)
        slow = fis.evaluate_reference(point)
        for name in fis.output_names:
            assert fast[name] == pytest.approx(slow[name], abs=1e-12)


def test_no_rule_fired_hold_in_the_fast_scalar_path():
    text = OPERATORS.replace("AND", "product").replace("OR", "max").replace(
        "on_no_rule_fired: {action: default, value: -1.5}", "on_no_rule_fired: {action: hold, value: 7}")
    fis = fuzzyspec.loads(text)
    quiet = {"angle": -135.0, "d": 0.95, "s": 1.0}  # not near, not far, not ahead, not left: no rule fires
    assert fis.evaluate(quiet)["y"] == 7.0  # nothing held yet: the value
    fired = fis.evaluate({"angle": 0.0, "d": 0.5, "s": 2.0})["y"]
    assert fis.evaluate(quiet)["y"] == fired
    fis.reset()
    assert fis.evaluate(quiet)["y"] == 7.0


def test_errors_stay_the_same_in_the_fast_scalar_path():
    fis = fuzzyspec.loads(OPERATORS.replace("AND", "product").replace("OR", "max").replace(
        "on_no_rule_fired: {action: default, value: -1.5}", "on_no_rule_fired: {action: error}\non_out_of_range: error"))
    with pytest.raises(EvaluationError, match="no rule fired for output 'y'"):
        fis.evaluate({"angle": -135.0, "d": 0.95, "s": 1.0})
    with pytest.raises(EvaluationError, match="d = 2.5 is outside its range"):
        fis.evaluate({"angle": 0.0, "d": 2.5, "s": 1.0})
    with pytest.raises(EvaluationError, match="s is NaN"):
        fis.evaluate({"angle": 0.0, "d": 0.5, "s": math.nan})
    with pytest.raises(EvaluationError, match="missing value for 's'"):
        fis.evaluate({"angle": 0.0, "d": 0.5})
    with pytest.raises(EvaluationError, match="'x' is not an input or signal"):
        fis.evaluate({"angle": 0.0, "d": 0.5, "s": 1.0, "x": 2.0})
    with pytest.raises(EvaluationError, match="must be numbers"):
        fis.evaluate({"angle": 0.0, "d": "near", "s": 1.0})


@pytest.mark.parametrize("text", ["sgn(x) * 3", "side(-x) * 2", "abs(x - y) / 4", "wrap(x - y)", "wrap(x, 90)",
                                  "min(x, y, 3)", "max(x, -y)", "x / y", "-(x + 2) * y", "x / (y - y)", "(x - x) / (y - y)"])
def test_compiled_expressions_equal_the_tree_walk(text):
    kernel = compile_expression(parse(text))
    rng = np.random.default_rng(2)
    for x, y in [(0.0, 0.0), (-0.0, 1.0), (5.0, -3.0)] + [tuple(rng.uniform(-400, 400, 2)) for _ in range(50)]:
        env = {"x": float(x), "y": float(y)}
        with np.errstate(all="ignore"):
            expected = float(_evaluate(parse(text), env))
        got = kernel(env)
        assert (math.isnan(got) and math.isnan(expected)) or got == expected


def test_rule_heavy_files_use_the_numpy_strengths_and_agree():
    heavy = [fis for fis in (fuzzyspec.load(p) for p in sorted((Path(__file__).parent.parent / "rulebases").glob("*.yaml"))
                             if not p.stem.startswith("diagnostic_robot")) if len(fis.rules) > 64]  # the numpy route of the scalar path
    assert heavy
    for fis in heavy:
        test_every_rule_base_fast_paths_match_the_reference(Path(fis.source))


def test_a_compiled_system_pickles_and_evaluates_the_same_after():
    import pickle

    fis = fuzzyspec.load(Path(__file__).parent.parent / "rulebases" / "necessity.yaml")
    copy = pickle.loads(pickle.dumps(fis))
    point = {"breached": 0.7, "trend": 20.0, "block": 10.0}
    assert copy.evaluate(point) == fis.evaluate(point)


@pytest.mark.parametrize("path", RULEBASES, ids=lambda p: p.stem)
def test_scalar_and_batch_fast_paths_give_the_same_bits(path):
    # Every shipped file, the circular mean of fault_azimuth and its I² terms included:
    # both paths take arctan2 and powers from numpy (the lockstep runner relies on it).
    fis = fuzzyspec.load(path)
    x = random_points(fis, 300, seed=9)
    batch = fis.evaluate(x)
    for i in range(300):
        point = fis.evaluate({k: float(v[i]) for k, v in x.items()})
        alone = fis.evaluate({k: v[i:i + 1] for k, v in x.items()})  # a batch of one: numpy sums it pairwise
        for output in fis.output_names:
            assert point[output] == batch[output][i] == alone[output][0]


SINGLE_TERMS = """
schema_version: 1
name: ring
type: takagi_sugeno
on_out_of_range: RANGE
inputs:
  a: {range: {min: 0, max: 1}, terms: {heard: {shape: power, zero: 0, one: 1, exponent: 2}}}
  b: {range: {min: 0, max: 1}, terms: {heard: {shape: triangle, a: 0, b: 1, c: 2}}}
outputs:
  y: {}
rules:
  - {if: {a: heard}, then: {y: 10}}
  - {if: {b: heard}, then: {y: -5}}
"""


def test_single_term_inputs_clip_or_refuse_like_the_reference():
    clip = fuzzyspec.loads(SINGLE_TERMS.replace("RANGE", "clip"))
    for point in ({"a": 1.5, "b": -0.2}, {"a": -1.0, "b": 0.5}, {"a": 0.3, "b": 2.0}):
        assert clip.evaluate(point)["y"] == pytest.approx(clip.evaluate_reference(point)["y"], abs=1e-12)
    refuse = fuzzyspec.loads(SINGLE_TERMS.replace("RANGE", "error"))
    with pytest.raises(EvaluationError, match="b = 1.5 is outside its range"):
        refuse.evaluate({"a": 0.5, "b": 1.5})
