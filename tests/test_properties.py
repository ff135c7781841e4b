"""Property tests on random rule files (hypothesis, derandomized: CI sees the same examples).

- loading never raises anything but a located SpecError;
- a file that loads evaluates, at any finite input, to finite numbers inside its declared
  output range, or refuses with an EvaluationError — never NaN, infinity or a traceback;
- the scalar and the batch paths give the same numbers (or the same refusal).
The FLL round trip against fuzzylite is in tests/test_properties_fuzzylite.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import fuzzyspec  # noqa: E402
from fuzzyspec import EvaluationError, SpecError  # noqa: E402

SETTINGS = settings(max_examples=60, derandomize=True, deadline=None, suppress_health_check=list(HealthCheck))

# Numbers a careless or hostile author writes: ordinary, tiny, huge, zero, negative zero.
NUMBERS = st.one_of(st.floats(-100, 100, allow_nan=False), st.sampled_from([0.0, -0.0, 1e-300, 5e-324, 1e300, -1e300, 1.7e308, -1.7e308]))


@st.composite
def terms(draw, lo: float, hi: float) -> str:
    shape = draw(st.sampled_from(["triangle", "trapezoid", "left_shoulder", "right_shoulder", "gaussian", "constant"]))
    if shape == "constant":
        return f"{{shape: constant, level: {draw(st.floats(0, 1))!r}}}"
    if shape == "gaussian":
        return f"{{shape: gaussian, mean: {draw(NUMBERS)!r}, sigma: {draw(st.one_of(NUMBERS, st.floats(1e-3, 10)))!r}}}"
    count = {"triangle": 3, "trapezoid": 4}.get(shape, 2)
    inside = st.floats(lo - (hi - lo) / 2, hi + (hi - lo) / 2, allow_nan=False)
    values = sorted(draw(st.lists(st.one_of(inside, NUMBERS), min_size=count, max_size=count)))
    names = "abcd"[:count]
    return "{shape: " + shape + ", " + ", ".join(f"{n}: {v!r}" for n, v in zip(names, values)) + "}"


EXPRESSIONS = st.recursive(
    st.one_of(st.sampled_from(["x0", "x1", "s"]), NUMBERS.map(lambda v: repr(abs(v)))),
    lambda inner: st.one_of(
        st.tuples(inner, st.sampled_from(["+", "-", "*", "/"]), inner).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
        inner.map(lambda e: f"-{e}"),
        st.tuples(st.sampled_from(["wrap", "min", "max"]), inner, inner).map(lambda t: f"{t[0]}({t[1]}, {t[2]})"),
        st.tuples(st.sampled_from(["abs", "sgn", "side"]), inner).map(lambda t: f"{t[0]}({t[1]})"),
    ),
    max_leaves=6,
)


@st.composite
def rule_files(draw, types: tuple[str, ...] = ("mamdani", "takagi_sugeno")) -> str:
    mamdani = draw(st.sampled_from(types)) == "mamdani"
    lines = ["schema_version: 1", "name: random", f"type: {'mamdani' if mamdani else 'takagi_sugeno'}",
             "on_no_rule_fired: {action: default, value: 0}", f"on_out_of_range: {draw(st.sampled_from(['clip', 'extrapolate']))}",
             "inputs:"]
    labels = []
    for i in range(2):
        lo = draw(st.floats(-1000, 1000))
        hi = lo + draw(st.floats(1e-3, 2000))
        lines += [f"  x{i}:", f"    range: {{min: {lo!r}, max: {hi!r}}}"]
        if i == 0 and draw(st.booleans()):
            lines.append(f"    circular: {{period: {hi - lo!r}}}")
        n = draw(st.integers(1, 3))
        lines.append("    terms:")
        lines += [f"      t{k}: {draw(terms(lo, hi))}" for k in range(n)]
        labels.append([f"t{k}" for k in range(n)])
    if not mamdani:
        lines += ["signals:", "  s: {}"]
    lines.append("outputs:")
    if mamdani:
        n_out = draw(st.integers(1, 3))
        method = draw(st.sampled_from(["centroid", "bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum"]))
        exact = ", exact: true" if method == "centroid" and draw(st.booleans()) else ""
        lines += ["  y:", "    range: {min: -10, max: 10}", f"    defuzzifier: {{method: {method}, resolution: 101{exact}}}", "    terms:"]
        lines += [f"      o{k}: {draw(terms(-10.0, 10.0).filter(lambda t: 'gaussian' not in t or not exact))}" for k in range(n_out)]
        consequents = st.sampled_from([f"o{k}" for k in range(n_out)])
    else:
        ranged = draw(st.booleans())
        lines += ["  y: {range: {min: -10, max: 10}}" if ranged else "  y: {}"]
        consequents = st.one_of(NUMBERS.map(repr), EXPRESSIONS.map(lambda e: f"'{e}'"))
    lines.append("rules:")
    for _ in range(draw(st.integers(1, 5))):
        clause = ", ".join(f"x{i}: {draw(st.sampled_from(labels[i]))}" for i in range(2) if draw(st.booleans())) 
        if not clause:
            clause = f"x0: {labels[0][0]}"
        lines.append(f"  - {{if: {{{clause}}}, then: {{y: {draw(consequents)}}}, weight: {draw(st.floats(0, 1))!r}}}")
    return "\n".join(lines) + "\n"


def _load(text: str):
    try:
        return fuzzyspec.loads(text, "random.yaml")
    except SpecError as exc:
        assert all(str(p).startswith("random.yaml") for p in exc.problems), str(exc)
        return None


FINITE_INPUTS = st.floats(allow_nan=False, allow_infinity=False)


@SETTINGS
@given(rule_files())
def test_loading_a_random_file_either_works_or_says_where_it_is_wrong(text):
    _load(text)


def _points(fis, data) -> list[dict[str, float]]:
    points = []
    for _ in range(6):
        point = {}
        for name in fis.input_names:
            r = fis.input_spec(name).range
            point[name] = data.draw(st.one_of(st.floats(r.min, r.max), FINITE_INPUTS))
        for name in fis.signal_names:
            point[name] = data.draw(st.one_of(st.floats(-100, 100), FINITE_INPUTS))
        points.append(point)
    return points


def _scalar(fis, point):
    try:
        return fis.evaluate(point)
    except EvaluationError:
        return "refused"


@SETTINGS
@given(rule_files(), st.data())
def test_a_file_that_loads_gives_finite_numbers_in_range_and_both_paths_agree(text, data):
    fis = _load(text)
    if fis is None:
        return
    points = _points(fis, data)
    scalar = [_scalar(fis, p) for p in points]
    for point, out in zip(points, scalar):
        if out == "refused":
            continue
        for name, value in out.items():
            assert math.isfinite(value), (point, out)
            r = fis.output_spec(name).range
            if r is not None:
                assert r.min <= value <= r.max, (point, out)
    try:
        batch = fis.evaluate({k: np.array([p[k] for p in points]) for k in points[0]})
    except EvaluationError:
        assert "refused" in scalar  # the batch refuses only where some point does
        return
    for n, out in enumerate(scalar):
        assert out != "refused"
        for name, value in out.items():
            assert batch[name][n] == pytest.approx(value, rel=1e-9, abs=1e-9), (points[n], name)
