"""The FLL round trip on random Takagi–Sugeno rule files: fuzzylite, reading our export,
gives our outputs (the interop environment; skipped without pyfuzzylite).

Inputs are drawn inside their ranges, circular ones in [min, max) (the export asks its
caller to wrap them), including the floats next to every corner of every wrapped piece,
where a corner rounded apart from the engine's own wrapping would flip a rule on or off.
Mamdani files are left to tests/test_interop_fuzzylite.py: the two centroids' quadratures
differ by O(step²), which a random file's grid does not bound usefully.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fl = pytest.importorskip("fuzzylite")
pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import fuzzyspec  # noqa: E402
from fuzzyspec import EvaluationError, interop  # noqa: E402
from test_properties import SETTINGS, _load, rule_files  # noqa: E402

SETTINGS = settings(SETTINGS, max_examples=30)


def _corner_points(fis: fuzzyspec.FuzzySystem, name: str) -> list[float]:
    """The floats around each term corner moved by ± one period, inside [min, max)."""
    spec = fis.input_spec(name)
    if spec.circular is None:
        return []
    lo, hi, period = spec.range.min, spec.range.max, spec.circular.period
    points = []
    for term in spec.terms.values():
        for value in term.parameters().values():
            for shift in (period, -period):
                x = value + shift
                for _ in range(3):
                    x = math.nextafter(x, -math.inf)
                for _ in range(7):
                    if lo <= x < hi:
                        points.append(x)
                    x = math.nextafter(x, math.inf)
    return points


@SETTINGS
@given(rule_files(types=("takagi_sugeno",)), st.data())
def test_fuzzylite_reading_our_fll_gives_our_outputs(text, data):
    fis = _load(text)
    if fis is None:
        return
    try:
        fll = interop.export_text(fis, "fll")
    except fuzzyspec.SpecError:
        return  # not exportable (refused with its place: tests/test_interop_roundtrip.py)
    n = 8
    columns = {}
    for name in fis.input_names:
        r = fis.input_spec(name).range
        upper = math.nextafter(r.max, -math.inf) if fis.input_spec(name).circular else r.max
        drawn = [data.draw(st.floats(r.min, upper)) for _ in range(n)]
        columns[name] = drawn + _corner_points(fis, name)
    size = max(len(v) for v in columns.values())
    points = {k: np.resize(np.array(v, dtype=float), size) for k, v in columns.items()}
    for name in fis.signal_names:
        points[name] = np.resize(np.array([data.draw(st.floats(-100, 100)) for _ in range(n)]), size)
    engine = fl.FllImporter().from_string(fll)
    for k in range(size):  # point by point: fuzzylite 8's Function cannot take arrays, and a refusal
        point = {name: float(v[k]) for name, v in points.items()}  # of ours at one point leaves the others
        try:
            ours = fis.evaluate(point)
        except EvaluationError:
            continue
        for name, value in point.items():
            engine.input_variable(name).value = value
        engine.process()
        for name in fis.output_names:
            theirs = float(engine.output_variable(name).value)
            assert theirs == pytest.approx(ours[name], rel=1e-9, abs=1e-9), (point, fll)


@st.composite
def circular_files(draw) -> str:
    """A circular input whose first term reaches past the top of the range and whose second
    reaches below the bottom (each gets a wrapped piece), with a third between that does
    not overlap them: at a wrapped corner only one rule can fire, so a corner on the wrong
    float turns the output from that rule's value to the default."""
    period = draw(st.sampled_from([360.0, 2 * math.pi, 7.3, 100.0]))
    lo = draw(st.sampled_from([-period / 2, 0.0]))
    hi = lo + period
    fraction = st.floats(0.01, 0.3)
    # A side is vertical or at least 1% of the period wide: on a side a few 1e-10 wide the
    # two arithmetics (fl(x − p) − a against x − fl(a + p)) round the slope apart by 1e-4.
    side = st.one_of(st.just(0.0), st.floats(0.01, 0.2))
    c = hi + draw(fraction) * period
    b = c - draw(st.floats(0.05, 0.3)) * period
    a = b - draw(side) * period
    a2 = lo - draw(fraction) * period
    b2 = a2 + draw(side) * period
    c2 = b2 + draw(st.floats(0.05, 0.2)) * period
    mid = (lo + hi) / 2
    return f"""schema_version: 1
name: wrapped
type: takagi_sugeno
on_no_rule_fired: {{action: default, value: 0}}
inputs:
  h:
    range: {{min: {lo!r}, max: {hi!r}}}
    circular: {{period: {period!r}}}
    terms:
      top: {{shape: triangle, a: {a!r}, b: {b!r}, c: {c!r}}}
      bottom: {{shape: trapezoid, a: {a2!r}, b: {b2!r}, c: {(b2 + c2) / 2!r}, d: {c2!r}}}
      middle: {{shape: triangle, a: {mid - period / 8!r}, b: {mid!r}, c: {mid + period / 8!r}}}
outputs:
  y: {{range: {{min: -10, max: 10}}}}
rules:
  - {{if: {{h: top}}, then: {{y: 10}}}}
  - {{if: {{h: bottom}}, then: {{y: -10}}}}
  - {{if: {{h: middle}}, then: {{y: 0}}}}
"""


@SETTINGS
@given(circular_files())
def test_at_the_corners_of_wrapped_pieces_fuzzylite_gives_our_outputs(text):
    fis = fuzzyspec.loads(text, "wrapped.yaml")
    fll = interop.export_text(fis, "fll")
    xs = np.array(sorted(set(_corner_points(fis, "h"))))
    engine = fl.FllImporter().from_string(fll)
    engine.input_variable("h").value = xs   # (constant consequents: no Function, arrays are fine)
    engine.process()
    theirs = np.asarray(engine.output_variable("y").value, dtype=float)
    np.testing.assert_allclose(theirs, fis.evaluate({"h": xs})["y"], rtol=0, atol=1e-9)
