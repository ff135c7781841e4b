"""FLL / FIS export and import: round trips evaluate identically, refusals name the rule."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzy_diag import rulebases
from fuzzyspec import interop
from interop_helpers import random_points

DATA = Path(__file__).parent / "data" / "interop"
FORMATS = ("fll", "fis")


def rule_base_files() -> list[Path]:
    # diagnostic_robot.yaml (and its tuned alternative) are controller hierarchies, not rule files.
    return [p for p in rulebases.rule_files() if not p.stem.startswith("diagnostic_robot")]


def try_export(fis: fuzzyspec.FuzzySystem, to: str) -> str | None:
    try:
        return interop.export_text(fis, to)
    except fuzzyspec.SpecError:
        return None


def assert_same_outputs(a: fuzzyspec.FuzzySystem, b: fuzzyspec.FuzzySystem, points, tolerance: float = 1e-9) -> None:
    first, second = a.evaluate(points), b.evaluate(points)
    assert set(first) == set(second)
    for name in first:
        np.testing.assert_allclose(second[name], first[name], rtol=0, atol=tolerance, err_msg=name)


def round_trip(fis: fuzzyspec.FuzzySystem, to: str) -> fuzzyspec.FuzzySystem:
    text = interop.export_text(fis, to)
    return fuzzyspec.loads(interop.import_text(text, to, file=f"{fis.name}.{to}"))


EXAMPLES = {
    "ts_gaussian_weights": """
        schema_version: 1
        name: ts_gaussian_weights
        type: takagi_sugeno
        operators: {and: min, or: max}
        on_no_rule_fired: {action: default, value: 2.5}
        inputs:
          x:
            range: {min: -3, max: 3}
            terms:
              lo: {shape: gaussian, mean: -2, sigma: 0.7}
              mid: {shape: triangle, a: -1, b: 0, c: 1}
              hi: {shape: right_shoulder, a: 1, b: 2.5}
              edge: {shape: left_shoulder, a: -2.5, b: -2.5}
          y:
            range: {min: 0, max: 10}
            terms:
              low: {shape: trapezoid, a: 0, b: 0, c: 3, d: 6}
              high: {shape: trapezoid, a: 4, b: 7, c: 10, d: 10}
              ramp: {shape: power, zero: 2, one: 8, exponent: 1}
        outputs:
          z: {range: {min: -10, max: 10}}
        rules:
          - {if: {x: lo, y: low}, then: {z: -4}, weight: 0.7}
          - {if: {x: mid}, then: {z: 1.5}}
          - {if: {x: hi, y: [high]}, then: {z: 6}, weight: 0.25}
          - {if: {x: edge}, then: {z: -9}}
          - {if: {y: ramp}, then: {z: 2}}
        """,
    "ts_linear_disjoint_or": """
        schema_version: 1
        name: ts_linear_disjoint_or
        type: takagi_sugeno
        on_no_rule_fired: {action: default, value: 0}
        inputs:
          a:
            range: {min: 0, max: 10}
            terms:
              left: {shape: trapezoid, a: 0, b: 0, c: 2, d: 4}
              right: {shape: trapezoid, a: 6, b: 8, c: 10, d: 10}
              centre: {shape: triangle, a: 3, b: 5, c: 7}
          b:
            range: {min: -1, max: 1}
            terms:
              neg: {shape: left_shoulder, a: -1, b: 1}
              pos: {shape: right_shoulder, a: -1, b: 1}
        outputs:
          y: {}
        rules:
          - {if: {a: [left, right], b: neg}, then: {y: "2 * a - 3 * b + 1"}}
          - {if: {a: centre}, then: {y: "-(a / 4) + 0.5"}}
          - {if: {b: pos}, then: {y: 7}}
        """,
    "mamdani_overlapping_or": """
        schema_version: 1
        name: mamdani_overlapping_or
        type: mamdani
        operators: {and: product, implication: product}
        on_no_rule_fired: {action: default, value: 5}
        inputs:
          t:
            range: {min: 0, max: 10}
            terms:
              cold: {shape: left_shoulder, a: 2, b: 5}
              warm: {shape: triangle, a: 2, b: 5, c: 8}
              hot: {shape: right_shoulder, a: 5, b: 8}
              exact: {shape: singleton, at: 5}
        outputs:
          p:
            range: {min: 0, max: 10}
            terms:
              small: {shape: triangle, a: 0, b: 0, c: 6}
              big: {shape: gaussian, mean: 8, sigma: 1.5}
            defuzzifier: {method: centroid, resolution: 801}
        rules:
          - {if: {t: [cold, warm]}, then: {p: small}}
          - {if: {t: hot}, then: {p: big}, weight: 0.9}
          - {if: {t: exact}, then: {p: big}}
        """,
}


def example(name: str) -> fuzzyspec.FuzzySystem:
    return fuzzyspec.loads(textwrap.dedent(EXAMPLES[name]), f"{name}.yaml")


@pytest.mark.parametrize("to", FORMATS)
@pytest.mark.parametrize("path", rule_base_files(), ids=lambda p: p.stem)
def test_rule_base_round_trip_evaluates_identically(path, to):
    fis = fuzzyspec.load(path)
    if try_export(fis, to) is None:
        pytest.skip(f"{path.name} is not exportable to {to} (refusal tested separately)")
    assert_same_outputs(fis, round_trip(fis, to), random_points(fis, 3000, seed=7))


def test_every_avoidance_and_navigation_rule_base_exports_to_fll():
    exported = {p.stem for p in rule_base_files() if try_export(fuzzyspec.load(p), "fll")}
    assert {"navigation", "static_avoidance", "dynamic_avoidance", "necessity", "urgency"} <= exported


@pytest.mark.parametrize("to", FORMATS)
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_round_trip_evaluates_identically(name, to):
    fis = example(name)
    assert_same_outputs(fis, round_trip(fis, to), random_points(fis, 3000, seed=3, margin=0.2))


def test_circular_input_comes_back_circular_with_its_original_terms():
    fis = fuzzyspec.load(rulebases.resolve("builtin:urgency"))
    for to in FORMATS:
        back = round_trip(fis, to)
        trend = back.input_spec("trend")
        assert trend.circular is not None and trend.circular.period == 360
        assert set(trend.terms) == set(fis.input_spec("trend").terms)
        assert len(back.rules) == len(fis.rules)
        # Outside [min, max) the input wraps, as in the original.
        point = {"breached": 0.5, "trend": 540.0}
        assert back.evaluate(point) == pytest.approx(fis.evaluate(point), abs=1e-12)


def test_wrapped_piece_makes_the_exported_input_exact_inside_the_range():
    text = interop.export_text(fuzzyspec.load(rulebases.resolve("builtin:urgency")), "fll")
    assert "term: Approach_wrap Trapezoid -315 -225 -135 -45" in text
    assert "(trend is Approach or trend is Approach_wrap)" in text


def test_parameter_orders_follow_each_format():
    fis = example("ts_gaussian_weights")
    fll, fis_text = interop.export_text(fis, "fll"), interop.export_text(fis, "fis")
    assert "term: lo Gaussian -2 0.7" in fll          # FLL: mean, standard deviation
    assert "'lo':'gaussmf',[0.7 -2]" in fis_text      # FIS: sigma, centre
    assert "term: hi Ramp 1 2.5" in fll               # rising ramp: start < end
    assert "term: edge Trapezoid -inf -inf -2.5 -2.5" in fll  # vertical step: Ramp is undefined there


# A table whose cells are sign consequents, as Table 3's were before issue 10 gave static
# avoidance its pass_side signal (navigation.yaml still has some; this does not depend on it).
SIGN_TABLE = """\
schema_version: 1
name: sign_table
type: takagi_sugeno
operators: {and: product, or: max}
on_no_rule_fired: {action: default, value: 0.0}
constants:
  L3: {value: 24.0, unit: deg}
inputs:
  theta_obs:
    unit: deg
    range: {min: -90, max: 90}
    terms:
      N: {shape: left_shoulder, a: -30, b: 0}
      Z: {shape: triangle, a: -30, b: 0, c: 30}
      P: {shape: right_shoulder, a: 0, b: 30}
signals:
  theta_fault: {unit: deg}
outputs:
  steering: {unit: deg, range: {min: -30, max: 30}}
tables:
  - name: Table 3 (sign)
    output: steering
    columns: {input: theta_obs, terms: [N, Z, P]}
    rows:
      - when: {}
        cells: {N: 10, Z: "side(theta_fault - theta_obs) * L3", P: -10}
"""


def sign_table(folder):
    path = folder / "sign_table.yaml"
    path.write_text(SIGN_TABLE, encoding="utf-8")
    return fuzzyspec.load(path)


def test_sign_consequents_export_to_fll_as_comparisons(tmp_path):
    fis = sign_table(tmp_path)
    text = interop.export_text(fis, "fll")
    functions = [line for line in text.splitlines() if line.strip().startswith("term:") and " Function " in line]
    assert functions and all("ge(" in f and "side(" not in f for f in functions)


def test_fis_refuses_sign_consequents_naming_the_rule(tmp_path):
    with pytest.raises(fuzzyspec.SpecError) as caught:
        interop.export_text(sign_table(tmp_path), "fis")
    messages = [p.message for p in caught.value.problems]
    assert any("side(" in m and "Table" in m and "not an affine function" in m for m in messages)
    assert all(p.location.line for p in caught.value.problems)


def test_fis_refuses_an_or_of_overlapping_labels_in_takagi_sugeno():
    fis = fuzzyspec.loads(textwrap.dedent(EXAMPLES["ts_linear_disjoint_or"]).replace("[left, right]", "[left, centre]"), "or.yaml")
    with pytest.raises(fuzzyspec.SpecError, match=r"rules\[1\].*a is \(left or centre\).*cannot be said inside an AND"):
        interop.export_text(fis, "fis")
    interop.export_text(fis, "fll")  # FLL can say it: (a is left or a is centre)


@pytest.mark.parametrize("to", FORMATS)
def test_power_terms_are_refused_at_their_line(to):
    path = rulebases.resolve("builtin:fault_azimuth_literal")
    with pytest.raises(fuzzyspec.SpecError) as caught:
        interop.export_file(path, to)
    first = caught.value.problems[0]
    assert "power(zero=0, one=1, exponent=2)" in first.message
    assert "heard" in path.read_text().splitlines()[first.location.line - 1]


def test_circular_output_is_refused():
    with pytest.raises(fuzzyspec.SpecError, match="output 'theta_fault' is circular"):
        interop.export_file(rulebases.resolve("builtin:fault_azimuth"), "fll")


def test_fis_refuses_a_mamdani_default_that_matlab_cannot_give():
    text = textwrap.dedent(EXAMPLES["mamdani_overlapping_or"]).replace("hot: {shape: right_shoulder, a: 5, b: 8}", "hot: {shape: triangle, a: 6, b: 8, c: 9}")
    text = text.replace("value: 5}", "value: 0}")  # not the middle of [0, 10], and 9..10 fires no rule
    fis = fuzzyspec.loads(text, "gap.yaml")
    with pytest.raises(fuzzyspec.SpecError, match="middle of the range"):
        interop.export_text(fis, "fis")


# -- files written in the tools' own formats ----------------------------------------------
def test_heater_fis_imports_and_evaluates_by_hand():
    fis = fuzzyspec.loads(interop.import_file(DATA / "heater.fis"))
    # error=1: zero 0.5, pos 0.5; rate=0: falling 0.5, rising 0.5. Rules: pos -> 0 (0.5);
    # zero&falling -> 4*1 - 10*0 + 50 = 54 (0.25); zero&rising -> 54 (0.8 * 0.25).
    expected = (0.5 * 0 + 0.25 * 54 + 0.2 * 54) / (0.5 + 0.25 + 0.2)
    assert fis.evaluate({"error": 1.0, "rate": 0.0})["power"] == pytest.approx(expected, abs=1e-12)
    # MATLAB gives the middle of the range when no rule fires; a rule always fires here.
    assert fis.spec.outputs["power"].on_no_rule_fired.value == 50


def test_fan_speed_fis_imports_comments_spacing_and_or_rules():
    fis = fuzzyspec.loads(interop.import_file(DATA / "fan_speed.fis"))
    assert fis.input_spec("temperature").terms["hot"].shape == "right_shoulder"
    assert fis.input_spec("humidity").terms["dry"].sigma == 20  # gaussmf [sigma c]
    # Hot (fully) and nothing else: the 'fast' triangle (60, 100, 100), centroid 86.67.
    value = fis.evaluate({"temperature": 35.0, "humidity": 0.0})["speed"]
    assert value == pytest.approx((60 + 100 + 100) / 3, abs=0.05)
    assert fis.spec.outputs["speed"].defuzzifier.resolution == 101  # evalfis's default


def test_dimmer_fll_imports_functions_and_signals():
    fis = fuzzyspec.loads(interop.import_file(DATA / "dimmer.fll"))
    assert fis.signal_names == ("offset",)
    # ambient 0.5: MEDIUM only -> 0.5 + offset / 10.
    assert fis.evaluate({"ambient": 0.5, "offset": 3.0})["power"] == pytest.approx(0.8)
    # ambient 0.125: DARK 0.5 (and NIGHT 0.5): max, not sum -> HIGH alone.
    assert fis.evaluate({"ambient": 0.125, "offset": 0.0})["power"] == pytest.approx(0.75)


def test_blower_fll_imports_infinite_trapezoids_and_keeps_the_or_rule_whole():
    fis = fuzzyspec.loads(interop.import_file(DATA / "blower.fll"))
    terms = fis.input_spec("pressure").terms
    assert (terms["low"].shape, terms["high"].shape) == ("left_shoulder", "right_shoulder")
    assert fis.spec.outputs["flow"].defuzzifier.resolution == 501
    assert len(fis.rules) == 4
    assert fis.rules[3].condition is not None and fis.rules[3].condition.text() == "pressure is high or load is light"


# -- what import refuses ------------------------------------------------------------------
def fis_with(old: str, new: str) -> str:
    text = (DATA / "heater.fis").read_text()
    assert old in text
    return text.replace(old, new)


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("'trimf',[-2 0 2]", "'linsmf',[2 4]", "membership function 'linsmf' has no counterpart"),
        ("'trimf',[-2 0 2]", "'gbellmf',[2 -4 0]", "slope must be > 0"),
        ("2 1, 2 (1) : 1", "2 1, -2 (1) : 1", "negative output index"),
        ("2 1, 2 (1) : 1", "2.2 1, 2 (1) : 1", "hedge"),
        ("DefuzzMethod='wtaver'", "DefuzzMethod='mean'", "DefuzzMethod 'mean'"),
        ("NumRules=4", "NumRules=5", "NumRules=5 but"),
        ("Range=[-5 5]", "Range=[5 -5]", "Range must be"),
        ("Name='rate'", "Name='rate'\nColour='red'", "'Colour' is not understood"),
    ],
)
def test_fis_import_refuses_what_it_does_not_understand_naming_the_line(old, new, message):
    text = fis_with(old, new)
    with pytest.raises(fuzzyspec.SpecError) as caught:
        interop.import_text(text, "fis", "bad.fis")
    problem = caught.value.problems[0]
    assert message in problem.message
    assert problem.location.file == "bad.fis" and problem.location.line is not None
    line = text.splitlines()[problem.location.line - 1]
    assert new.splitlines()[-1].split("=")[0].split(",")[0].strip() in line or message.startswith("NumRules")


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("term: MEDIUM Triangle", "term: MEDIUM Spike", "term shape 'Spike'"),
        ("term: MEDIUM Triangle 0.250 0.500 0.750", "term: MEDIUM Bell 0.5 -0.25 2", "width must be > 0"),
        ("then power is LOW", "then power is very LOW", "hedges"),
        ("Function 0.5 + offset / 10", "Function sin(offset)", "'sin' has no counterpart"),
        ("Triangle 0.250 0.500 0.750", "Triangle 0.250 0.500 0.750 0.5", "height"),
    ],
)
def test_fll_import_refuses_what_it_does_not_understand_naming_the_line(old, new, message):
    text = (DATA / "dimmer.fll").read_text()
    assert old in text
    text = text.replace(old, new)
    with pytest.raises(fuzzyspec.SpecError) as caught:
        interop.import_text(text, "fll", "bad.fll")
    problem = caught.value.problems[0]
    assert message in problem.message
    assert problem.location.line == next(k for k, l in enumerate(text.splitlines(), 1) if new.split("\n")[0] in l)
