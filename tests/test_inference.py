"""Takagi–Sugeno and Mamdani inference against values computed by hand."""

import math
import textwrap

import numpy as np
import pytest

import fuzzyspec
from fuzzyspec import EvaluationError

TWO_BY_TWO = """
schema_version: 1
name: two_by_two
type: takagi_sugeno
operators: {and: AND_OP}
on_no_rule_fired: {action: error}
inputs:
  x:
    range: {min: 0, max: 10}
    terms:
      lo: {shape: left_shoulder, a: 0, b: 10}
      hi: {shape: right_shoulder, a: 0, b: 10}
  y:
    range: {min: 0, max: 10}
    terms:
      lo: {shape: left_shoulder, a: 0, b: 10}
      hi: {shape: right_shoulder, a: 0, b: 10}
outputs:
  out: {}
rules:
  - {if: {x: lo, y: lo}, then: {out: 1}}
  - {if: {x: lo, y: hi}, then: {out: 2}}
  - {if: {x: hi, y: lo}, then: {out: 3}}
  - {if: {x: hi, y: hi}, then: {out: 4}, weight: 0.5}
"""


def two_by_two(and_op="product"):
    return fuzzyspec.loads(TWO_BY_TWO.replace("AND_OP", and_op))


def test_takagi_sugeno_product_with_weight_in_both_sums():
    # x=2: lo .8 hi .2; y=6: lo .4 hi .6; the last rule's weight 0.5 counts in both sums.
    w = [0.8 * 0.4, 0.8 * 0.6, 0.2 * 0.4, 0.2 * 0.6 * 0.5]
    expected = (w[0] * 1 + w[1] * 2 + w[2] * 3 + w[3] * 4) / sum(w)
    assert two_by_two().evaluate({"x": 2.0, "y": 6.0})["out"] == pytest.approx(expected, abs=1e-12)


def test_takagi_sugeno_min_and():
    w = [0.4, 0.6, 0.2, 0.2 * 0.5]
    expected = (w[0] * 1 + w[1] * 2 + w[2] * 3 + w[3] * 4) / sum(w)
    assert two_by_two("min").evaluate({"x": 2.0, "y": 6.0})["out"] == pytest.approx(expected, abs=1e-12)


def test_weight_zero_switches_a_rule_off():
    fis = fuzzyspec.loads(TWO_BY_TWO.replace("AND_OP", "product").replace("weight: 0.5", "weight: 0"))
    w = [0.8 * 0.4, 0.8 * 0.6, 0.2 * 0.4]
    expected = (w[0] * 1 + w[1] * 2 + w[2] * 3) / sum(w)
    assert fis.evaluate({"x": 2.0, "y": 6.0})["out"] == pytest.approx(expected, abs=1e-12)


def test_scalars_give_floats_and_arrays_give_arrays_with_the_same_numbers():
    fis = two_by_two()
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 10, (2, 7, 9))
    batch = fis.evaluate({"x": x, "y": y})["out"]
    assert batch.shape == (7, 9)
    loop = np.array([[fis.evaluate({"x": x[i, j], "y": y[i, j]})["out"] for j in range(9)] for i in range(7)])
    assert isinstance(fis.evaluate({"x": 1.0, "y": 2.0})["out"], float)
    assert np.array_equal(batch, loop)


def test_scalar_and_array_inputs_broadcast_together():
    fis = two_by_two()
    out = fis.evaluate({"x": np.array([1.0, 2.0, 3.0]), "y": 6.0})["out"]
    assert out.shape == (3,)
    assert out[1] == fis.evaluate({"x": 2.0, "y": 6.0})["out"]


OR_AND_ANY = """
schema_version: 1
name: labels
type: takagi_sugeno
on_no_rule_fired: {action: default, value: -1}
inputs:
  x:
    range: {min: 0, max: 3}
    terms:
      a: {shape: triangle, a: 0, b: 1, c: 2}
      b: {shape: triangle, a: 1, b: 2, c: 3}
  y:
    range: {min: 0, max: 1}
    terms:
      on: {shape: right_shoulder, a: 0, b: 1}
outputs:
  out: {}
rules:
  - {if: {x: [a, b], y: any}, then: {out: 10}}
  - {if: {y: on}, then: {out: 20}}
"""


def test_a_list_of_labels_is_their_max_and_any_is_dont_care():
    fis = fuzzyspec.loads(OR_AND_ANY)
    # x = 1.25: a .75, b .25 -> OR = .75; y = 0.5 -> on .5
    expected = (0.75 * 10 + 0.5 * 20) / (0.75 + 0.5)
    assert fis.evaluate({"x": 1.25, "y": 0.5})["out"] == pytest.approx(expected, abs=1e-12)


def test_probabilistic_or():
    fis = fuzzyspec.loads(OR_AND_ANY.replace("type: takagi_sugeno", "type: takagi_sugeno\noperators: {or: probor}"))
    degree = 0.75 + 0.25 - 0.75 * 0.25
    expected = (degree * 10 + 0.5 * 20) / (degree + 0.5)
    assert fis.evaluate({"x": 1.25, "y": 0.5})["out"] == pytest.approx(expected, abs=1e-12)


CIRCULAR = """
schema_version: 1
name: circle
type: takagi_sugeno
inputs:
  angle:
    unit: deg
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      F: {shape: triangle, a: -90, b: 0, c: 90}
      B: {shape: triangle, a: 90, b: 180, c: 270}
      L: {shape: right_shoulder, a: 90, b: 135}
outputs:
  out: {}
rules:
  - {if: {angle: F}, then: {out: 0}}
  - {if: {angle: B}, then: {out: 1}}
  - {if: {angle: L}, then: {out: 2}}
"""


def test_a_set_centred_on_180_covers_minus_180():
    fis = fuzzyspec.loads(CIRCULAR)
    degrees = fis.explain({"angle": -170.0}).inputs["angle"].memberships
    assert degrees["B"] == pytest.approx((270 - 190) / 90)
    assert degrees["F"] == 0.0
    # A shoulder does not wrap round: L is full up to +180 and empty just past -180.
    assert degrees["L"] == 0.0
    assert fis.explain({"angle": 170.0}).inputs["angle"].memberships["L"] == 1.0


def test_memberships_for_plots_wrap_like_evaluate():
    fis = fuzzyspec.loads(CIRCULAR)
    assert fis.memberships("angle", np.array([190.0]))["B"] == pytest.approx(fis.memberships("angle", np.array([-170.0]))["B"])


def test_circular_inputs_wrap_any_angle():
    fis = fuzzyspec.loads(CIRCULAR)
    assert fis.evaluate({"angle": 190.0}) == fis.evaluate({"angle": -170.0})
    assert fis.evaluate({"angle": 720.0 + 30.0}) == fis.evaluate({"angle": 30.0})


CIRCULAR_OUTPUT = """
schema_version: 1
name: azimuth
type: takagi_sugeno
inputs:
  left: {range: {min: 0, max: 1}, terms: {on: {shape: power, exponent: 2}}}
  right: {range: {min: 0, max: 1}, terms: {on: {shape: power, exponent: 2}}}
outputs:
  theta: {unit: deg, CIRCULAR}
rules:
  - {if: {left: on}, then: {theta: 170}}
  - {if: {right: on}, then: {theta: -170}}
"""


def test_circular_output_is_the_weighted_circular_mean():
    circular = fuzzyspec.loads(CIRCULAR_OUTPUT.replace("CIRCULAR", "circular: {period: 360}"))
    plain = fuzzyspec.loads(CIRCULAR_OUTPUT.replace(", CIRCULAR", ""))
    # Equal sounds at +170 and -170: the source is behind (180), not ahead (0).
    assert abs(circular.evaluate({"left": 1.0, "right": 1.0})["theta"]) == pytest.approx(180.0)
    assert plain.evaluate({"left": 1.0, "right": 1.0})["theta"] == pytest.approx(0.0)
    # Unequal: weights 1 and 0.25 (0.5 squared).
    w1, w2 = 1.0, 0.25
    s = w1 * math.sin(math.radians(170)) + w2 * math.sin(math.radians(-170))
    c = w1 * math.cos(math.radians(170)) + w2 * math.cos(math.radians(-170))
    expected = math.degrees(math.atan2(s, c))
    assert circular.evaluate({"left": 1.0, "right": 0.5})["theta"] == pytest.approx(expected, abs=1e-9)


def test_signals_feed_consequent_expressions():
    fis = fuzzyspec.loads(
        """
        schema_version: 1
        name: signals
        type: takagi_sugeno
        constants: {L3: {value: 12, unit: deg}}
        inputs:
          d: {range: {min: 0, max: 1}, terms: {near: {shape: left_shoulder, a: 0, b: 1}}}
        signals:
          theta_boundary: {unit: deg}
        outputs:
          steer: {}
        rules:
          - {if: {d: near}, then: {steer: "-sgn(theta_boundary) * L3"}}
        """.replace("\n        ", "\n")
    )
    assert fis.evaluate({"d": 0.2, "theta_boundary": 35.0})["steer"] == pytest.approx(-12.0)
    assert fis.evaluate({"d": 0.2, "theta_boundary": -35.0})["steer"] == pytest.approx(12.0)
    both = fis.evaluate({"d": 0.2, "theta_boundary": np.array([35.0, -35.0])})["steer"]
    assert both == pytest.approx([-12.0, 12.0])


GAPPY = """
schema_version: 1
name: gappy
type: takagi_sugeno
POLICY
on_out_of_range: RANGE
inputs:
  x: {range: {min: 0, max: 10}, terms: {low: {shape: trapezoid, a: 0, b: 0, c: 2.5, d: 5}}}
outputs:
  out: {}
rules:
  - {if: {x: low}, then: {out: 7}}
"""


def gappy(policy="on_no_rule_fired: {action: error}", out_of_range="clip"):
    return fuzzyspec.loads(GAPPY.replace("POLICY", policy).replace("RANGE", out_of_range), "gappy.yaml")


def test_no_rule_fired_default():
    fis = gappy("on_no_rule_fired: {action: default, value: -3}")
    assert fis.evaluate({"x": 8.0})["out"] == -3.0
    assert fis.evaluate({"x": np.array([1.0, 8.0])})["out"].tolist() == [7.0, -3.0]


def test_yaml_1_1_booleans_are_plain_words():
    # 'on', 'off', 'yes', 'no' are ordinary labels, not True/False.
    fis = fuzzyspec.loads(OR_AND_ANY)
    assert "on" in fis.spec.inputs["y"].terms


def test_no_rule_fired_hold_keeps_the_last_value():
    fis = gappy("on_no_rule_fired: {action: hold, value: -3}")
    assert fis.evaluate({"x": 8.0})["out"] == -3.0  # nothing held yet: the value
    assert fis.evaluate({"x": 1.0})["out"] == 7.0
    assert fis.evaluate({"x": 8.0})["out"] == 7.0
    fis.reset()
    assert fis.evaluate({"x": 8.0})["out"] == -3.0


def test_no_rule_fired_error_names_the_output_and_point():
    with pytest.raises(EvaluationError, match="gappy.yaml: no rule fired for output 'out' \\(x=8\\)"):
        gappy().evaluate({"x": 8.0})


def test_out_of_range_clip_and_error():
    assert gappy("", "clip").evaluate({"x": -4.0})["out"] == 7.0
    with pytest.raises(EvaluationError, match="x = 12 is outside its range \\[0, 10\\]"):
        gappy("", "error").evaluate({"x": 12.0})
    with pytest.raises(EvaluationError, match="at \\(1,\\)"):
        gappy("", "error").evaluate({"x": np.array([1.0, 12.0])})


def test_nan_missing_and_unknown_inputs_are_errors():
    fis = gappy()
    with pytest.raises(EvaluationError, match="x is NaN"):
        fis.evaluate({"x": float("nan")})
    with pytest.raises(EvaluationError, match="missing value for 'x'"):
        fis.evaluate({})
    with pytest.raises(EvaluationError, match="'xx' is not an input or signal of gappy \\(did you mean 'x'\\?\\)"):
        fis.evaluate({"x": 1.0, "xx": 2.0})


# -- Mamdani ---------------------------------------------------------------------------
MAMDANI = """
schema_version: 1
name: necessity
type: mamdani
inputs:
  a: {range: {min: 0, max: 1}, terms: {hi: {shape: right_shoulder, a: 0, b: 1}}}
  b: {range: {min: 0, max: 1}, terms: {hi: {shape: right_shoulder, a: 0, b: 1}}}
outputs:
  y:
    range: {min: 0, max: 1}
    terms:
      Low: {shape: triangle, a: 0, b: 0.25, c: 0.5}
      High: {shape: triangle, a: 0.5, b: 0.75, c: 1}
    defuzzifier: {method: METHOD, resolution: RES}
rules:
  - {if: {a: hi}, then: {y: Low}}
  - {if: {b: hi}, then: {y: High}}
"""


def mamdani(method="centroid", resolution=1001):
    return fuzzyspec.loads(MAMDANI.replace("METHOD", method).replace("RES", str(resolution)))


def polygon_centroid_x(points):
    """Exact area and x-centroid of a polygon (shoelace), independent of the engine."""
    area = moment = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        cross = x0 * y1 - x1 * y0
        area += cross / 2
        moment += (x0 + x1) * cross / 6
    return area, moment


def test_mamdani_centroid_matches_the_exact_area_integral():
    # Low clipped at 0.6 and High clipped at 0.3: two disjoint trapezoids.
    low = [(0.0, 0.0), (0.5, 0.0), (0.35, 0.6), (0.15, 0.6)]
    high = [(0.5, 0.0), (1.0, 0.0), (0.925, 0.3), (0.575, 0.3)]
    (a1, m1), (a2, m2) = polygon_centroid_x(low), polygon_centroid_x(high)
    exact = (m1 + m2) / (a1 + a2)
    coarse = mamdani(resolution=101).evaluate({"a": 0.6, "b": 0.3})["y"]
    fine = mamdani(resolution=10001).evaluate({"a": 0.6, "b": 0.3})["y"]
    assert fine == pytest.approx(exact, abs=1e-6)
    assert abs(fine - exact) < abs(coarse - exact)  # the grid converges to the integral


def test_mamdani_defuzzifiers_on_a_right_triangle():
    point = {"a": 1.0, "b": 0.0}
    results = {}
    for method in ("centroid", "bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum"):
        source = MAMDANI.replace("Low: {shape: triangle, a: 0, b: 0.25, c: 0.5}", "Low: {shape: triangle, a: 0, b: 0, c: 1}")
        results[method] = fuzzyspec.loads(source.replace("METHOD", method).replace("RES", "20001")).evaluate(point)["y"]
    assert results["centroid"] == pytest.approx(1 / 3, abs=1e-6)
    assert results["bisector"] == pytest.approx(1 - 1 / math.sqrt(2), abs=1e-4)
    assert results["smallest_of_maximum"] == 0.0
    assert results["largest_of_maximum"] == 0.0
    assert results["mean_of_maximum"] == 0.0


def test_mamdani_maximum_defuzzifiers_on_a_plateau():
    point = {"a": 0.6, "b": 0.0}  # Low clipped at 0.6: plateau on [0.15, 0.35]
    som = mamdani("smallest_of_maximum", 2001).evaluate(point)["y"]
    lom = mamdani("largest_of_maximum", 2001).evaluate(point)["y"]
    mom = mamdani("mean_of_maximum", 2001).evaluate(point)["y"]
    assert som == pytest.approx(0.15, abs=1e-3)
    assert lom == pytest.approx(0.35, abs=1e-3)
    assert mom == pytest.approx(0.25, abs=1e-3)


def test_mamdani_batch_equals_scalar_loop():
    fis = mamdani()
    rng = np.random.default_rng(7)
    a, b = rng.uniform(0, 1, (2, 50))
    batch = fis.evaluate({"a": a, "b": b})["y"]
    loop = [fis.evaluate({"a": a[i], "b": b[i]})["y"] for i in range(50)]
    assert np.array_equal(batch, np.array(loop))


def test_mamdani_no_rule_fired_follows_the_policy():
    fis = fuzzyspec.loads(MAMDANI.replace("METHOD", "centroid").replace("RES", "101").replace(
        "type: mamdani", "type: mamdani\non_no_rule_fired: {action: default, value: 0.5}"))
    assert fis.evaluate({"a": 0.0, "b": 0.0})["y"] == 0.5


def test_explain_reports_strengths_and_the_aggregated_set():
    fis = mamdani(resolution=101)
    explanation = fis.explain({"a": 0.6, "b": 0.3})
    assert [r.strength for r in explanation.rules] == pytest.approx([0.6, 0.3])
    out = explanation.outputs["y"]
    assert out.universe.shape == out.aggregated.shape == (101,)
    assert out.aggregated.max() == pytest.approx(0.6)
    assert out.term_activations == pytest.approx({"Low": 0.6, "High": 0.3})
    text = explanation.format()
    assert "if a is hi then y is Low" in text and "0.6000" in text
