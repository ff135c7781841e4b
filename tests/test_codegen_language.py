"""The C of the rule language beyond the paper: every t-norm and s-norm, the aggregations,
the orders of padding, hedges, and what each feature refuses when its emitter is missing.

The shapes, hedges, trees, weighted_sum and extrapolate run through the synthetic files
of tests/data/codegen/ in test_codegen.py (curved_ts, mamdani_curved, mamdani_points);
here each operator is set in turn in a file built to tell them apart.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzyspec.codegen import CodegenRefusal, generate_c
from fuzzyspec.codegen import context as codegen_context
from fuzzyspec.codegen import mamdani, module, norms_c, shapes, takagi_sugeno
from fuzzyspec.codegen.binding import CEvaluationError, CompiledSystem
from fuzzyspec.codegen.compiler import have_compiler

from codegen_points import CXX, compare, cpp_errors, points

needs_cc = pytest.mark.skipif(not have_compiler(), reason="no C compiler on this machine (set $CC or install "
                                                          "gcc/clang): the generated C cannot be built here")
DATA = Path(__file__).parent / "data" / "codegen"
PAIRS = [("min", "max"), ("product", "probor"), ("bounded_difference", "bounded_sum"), ("drastic", "drastic"),
         ("einstein", "einstein"), ("hamacher", "hamacher"), ("nilpotent_min", "nilpotent_max"),
         # the OR that may round to 1 + 2^-52 (clamped at 1, as the engine) read by an AND that asks "= 1"
         ("drastic", "probor"), ("drastic", "einstein"), ("nilpotent_min", "hamacher")]
# drastic and nilpotent branch on "= 1", "= 0", "a + b > 1": a degree within float rounding of
# such a threshold takes the other branch in float, so only double can promise them.
FLOAT_PAIRS = [p for p in PAIRS if p[0] not in ("drastic", "nilpotent_min")]


def variant(folder: Path, name: str, old: str, new: str) -> Path:
    """A copy of tests/data/codegen/NAME.yaml with ``old`` replaced (which must be there)."""
    text = (DATA / f"{name}.yaml").read_text()
    assert old in text, (name, old)
    path = folder / f"{name}.yaml"
    path.write_text(text.replace(old, new))
    return path


def with_operators(folder: Path, t_norm: str, s_norm: str) -> Path:
    return variant(folder, "norms_ts", "operators: {and: product, or: probor}",
                   f"operators: {{and: {t_norm}, or: {s_norm}}}")


def line_of(path: Path, text: str) -> int:
    return next(n for n, line in enumerate(path.read_text().splitlines(), 1) if text in line)


# -- agreement ------------------------------------------------------------------------------------
@needs_cc
@pytest.mark.parametrize("t_norm, s_norm", PAIRS, ids=lambda v: v)
def test_every_norm_pair_gives_the_engines_numbers_in_double(t_norm, s_norm, tmp_path):
    fis = fuzzyspec.load(with_operators(tmp_path, t_norm, s_norm))
    result = compare(fis, CompiledSystem(fis), points(fis, 4_000), 1e-12)
    assert set(result["worst"]) == {"y", "z"}


@needs_cc
@pytest.mark.parametrize("t_norm, s_norm", FLOAT_PAIRS, ids=lambda v: v)
def test_every_continuous_norm_pair_holds_in_float(t_norm, s_norm, tmp_path):
    fis = fuzzyspec.load(with_operators(tmp_path, t_norm, s_norm))
    compare(fis, CompiledSystem(fis, precision="float"), points(fis, 4_000, seam=1e-4), 1e-5, float_inputs=True)


@needs_cc
@pytest.mark.parametrize("t_norm", ["bounded_difference", "einstein", "hamacher", "nilpotent_min"])
def test_rules_are_padded_where_the_engine_pads_them(t_norm, tmp_path, monkeypatch):
    """For these AND(w, 1) may differ from w in the last bit (bounded_difference loses every
    bit below 2^-53): the C pads each rule at its end to the engine's width, in the table
    rows (whose clause counts differ) and in the loop over list-form rules alike."""
    fis = fuzzyspec.load(with_operators(tmp_path, t_norm, "max"))
    straight = CompiledSystem(fis)
    assert "_clauses[3]" in straight.code.source           # the uneven table's clause counts
    monkeypatch.setattr(codegen_context, "STRAIGHT_LIST_RULES", 0)
    looped = CompiledSystem(fis)
    assert "norms_ts_rules[6][3]" in looped.code.source    # padded to the widest rule, 3 clauses
    for compiled in (straight, looped):
        compare(fis, compiled, points(fis, 3_000), 1e-12)


@needs_cc
def test_padding_decides_whether_a_tiny_rule_fired(tmp_path):
    """bounded_difference(m, 1) = m + 1 - 1 is 0 for m below 2^-53: the engine pads a
    one-clause rule (here as a list-form rule and as a table row with no clause) to the
    width of the two-clause rule, so an s_shape just past its start (m = 8e-18) fires
    nothing there; unpadded C would make y = 1."""
    path = tmp_path / "pad.yaml"
    path.write_text("""\
schema_version: 1
name: pad
type: takagi_sugeno
operators: {and: bounded_difference}
on_no_rule_fired: {action: default, value: 0}
inputs:
  x: {range: {min: 0, max: 1}, terms: {hi: {shape: s_shape, start: 0.5, end: 1}}}
  u: {range: {min: 0, max: 1}, terms: {on: {shape: right_shoulder, a: 0.9, b: 1}}}
outputs:
  y: {}
rules:
  - if: {x: hi, u: on}
    then: {y: 3}
  - if: {x: hi}
    then: {y: 1}
tables:
  - name: Row without clauses
    output: y
    columns: {input: x, terms: [hi]}
    rows:
      - when: {}
        cells: {hi: 1}
""")
    fis = fuzzyspec.load(path)
    point = {"x": 0.5 + 1e-9, "u": 0.0}
    assert 0.0 < fis.spec.inputs["x"].terms["hi"].mu(point["x"]) < 2.0 ** -53
    assert fis.evaluate(point)["y"] == 0.0         # nothing fired in the engine
    assert CompiledSystem(fis).evaluate(point)["y"] == 0.0   # either path unpadded would give 1


def test_min_and_product_are_not_padded():
    """AND with 1 is exact for them: the C of the paper's files does not pay for padding."""
    source = generate_c(fuzzyspec.load(DATA / "norms_ts.yaml")).source
    assert "mu[NORMS_TS_ONE]" not in source.split("int norms_ts_evaluate")[0]
    assert "_clauses" not in source


@needs_cc
@pytest.mark.parametrize("name, old, new", [
    ("mamdani_curved", "aggregation: probor", "aggregation: sum"),
    ("mamdani_points", "implication: min", "implication: product"),
], ids=["curved-sum", "points-product"])
@pytest.mark.parametrize("precision", ["double", "float"])
def test_mamdani_variants_agree(name, old, new, precision, tmp_path):
    fis = fuzzyspec.load(variant(tmp_path, name, old, new))
    compiled = CompiledSystem(fis, precision=precision)
    if precision == "double":
        compare(fis, compiled, points(fis, 3_000), 1e-12)
    else:
        compare(fis, compiled, points(fis, 3_000, seam=1e-4), 1e-5, float_inputs=True)


def test_each_mamdani_file_takes_the_defuzzifier_the_engine_takes(tmp_path):
    """Polyline terms are straight-sided: the exact centroid and the closed-form grid sum
    take them; product implication takes sorted kinks and the plain grid pass."""
    source = generate_c(fuzzyspec.load(DATA / "mamdani_points.yaml")).source
    assert "exact: Mamdani, exact centroid (closed form, exact_centroid.py)" in source
    assert "grid: Mamdani, centroid on 501 points (trapezoid rule, summed in closed form)" in source
    product = generate_c(fuzzyspec.load(variant(tmp_path, "mamdani_points", "implication: min",
                                                "implication: product"))).source
    assert "sorted kinks" in product and "grid: Mamdani, centroid on 501 points; " in product
    curved = generate_c(fuzzyspec.load(DATA / "mamdani_curved.yaml")).source
    assert "s *= 1.0 - level[j] * m[term[j]];" in curved      # probor: 1 - prod(1 - implied sets)


@needs_cc
def test_seldom_in_float_is_bounded_by_the_square_root_of_float_rounding(tmp_path):
    """seldom(m) = 1 - sqrt((1 - m)/2) has an unbounded slope at m = 1, where a float's
    spacing is 6e-8: float can promise that degree only to sqrt(3e-8 / 2) = 1.2e-4 (docs/codegen.md)."""
    path = tmp_path / "seldom.yaml"
    path.write_text("""\
schema_version: 1
name: seldom
type: takagi_sugeno
inputs:
  x: {range: {min: 0, max: 1}, terms: {lo: {shape: left_shoulder, a: 0, b: 1}}}
outputs:
  y: {defuzzifier: {method: weighted_sum}}
rules:
  - if: x is seldom lo
    then: {y: 1}
""")
    fis = fuzzyspec.load(path)
    pts = [{"x": float(np.float32(x))} for x in np.concatenate([np.linspace(0.0, 1e-6, 400), np.linspace(0, 0.99, 400)])]
    worst = {}
    for precision in ("double", "float"):
        c = CompiledSystem(fis, precision=precision)
        worst[precision] = max(abs(c.evaluate(p)["y"] - fis.evaluate(p)["y"]) for p in pts)
    assert worst["double"] <= 1e-15
    assert 1e-5 < worst["float"] <= 1.3e-4   # above 1e-5 (the limit the docs state is real), within the bound


# -- what each registry refuses, at its place in the file -------------------------------------------
def test_a_missing_hedge_is_refused_at_its_rule(monkeypatch):
    monkeypatch.delitem(norms_c.HEDGES, "seldom")
    path = DATA / "curved_ts.yaml"
    line = line_of(path, "v: seldom cos")                    # the rule, where its item begins
    with pytest.raises(CodegenRefusal, match=rf"curved_ts\.yaml:{line}:\d+: codegen cannot emit the hedge 'seldom'"):
        generate_c(fuzzyspec.load(path))


@pytest.mark.parametrize("name", ["points", "sigmoid_product", "cosine"])
def test_a_missing_curved_shape_is_refused_at_its_term(name, monkeypatch):
    monkeypatch.delitem(shapes.SHAPES, name)
    path = DATA / "curved_ts.yaml"
    with pytest.raises(CodegenRefusal) as exc:
        generate_c(fuzzyspec.load(path))
    assert re.match(rf".*curved_ts\.yaml:{line_of(path, f'shape: {name}')}:\d+: codegen cannot emit term shape '{name}'",
                    str(exc.value))


def test_a_missing_aggregation_or_method_or_range_policy_is_refused_at_its_key(monkeypatch):
    monkeypatch.setattr(mamdani, "AGGREGATIONS", ("max", "sum"))
    path = DATA / "mamdani_curved.yaml"
    with pytest.raises(CodegenRefusal, match=rf"mamdani_curved\.yaml:{line_of(path, 'operators:')}:\d+: "
                                             "codegen cannot emit aggregation 'probor'"):
        generate_c(fuzzyspec.load(path))
    monkeypatch.delitem(takagi_sugeno.METHODS, "weighted_sum")
    path = DATA / "curved_ts.yaml"
    with pytest.raises(CodegenRefusal, match=rf"curved_ts\.yaml:{line_of(path, '  total:')}:\d+: "
                                             "codegen cannot emit the Takagi-Sugeno method 'weighted_sum'"):
        generate_c(fuzzyspec.load(path))
    monkeypatch.setattr(module, "OUT_OF_RANGE", ("clip", "error"))
    with pytest.raises(CodegenRefusal, match=rf"curved_ts\.yaml:{line_of(path, 'on_out_of_range:')}:\d+: "
                                             "codegen cannot emit on_out_of_range 'extrapolate'"):
        generate_c(fuzzyspec.load(path))


# -- what the C says ---------------------------------------------------------------------------------
def test_derived_slots_are_named_and_commented_by_what_they_compute():
    source = generate_c(fuzzyspec.load(DATA / "curved_ts.yaml")).source
    enum = source.split("enum {")[1].split("};")[0]
    assert "CURVED_TS_v_not_poly,  /* v is not poly */" in enum
    assert "CURVED_TS_u_somewhat_fall_or_extremely_steep,  /* (u is somewhat fall or u is extremely steep), by probor */" in enum
    assert re.search(r"CURVED_TS_or_\d+,  /\* \(u is plateau or heading is back\), by probor \*/", enum)
    assert "points(2:0, 4:1" not in source                 # (a polyline of another file)
    assert "{x, mu} of points(0.5:0, 1:1, 2:0.6, 3:0) */" in source


@needs_cc
def test_extrapolate_reads_an_input_beyond_its_range_as_it_is():
    fis = fuzzyspec.load(DATA / "curved_ts.yaml")
    c = CompiledSystem(fis)
    inside, beyond = {"u": 10.0, "v": 2.0, "heading": 0.0, "k": 1.0}, {"u": 14.0, "v": 2.0, "heading": 0.0, "k": 1.0}
    assert fis.evaluate(beyond)["avg"] != fis.evaluate(inside)["avg"]   # not clipped: u = 14 reads differently
    for point in (inside, beyond):
        assert c.evaluate(point) == pytest.approx(fis.evaluate(point), rel=1e-12, abs=0)
    # u = inf read as it is makes a consequent in u infinite where its rule fires: both refuse
    # (issue 11: never a silent number), the engine naming the rule, the C with NOT_FINITE.
    infinite = {**beyond, "u": math.inf}
    with pytest.raises(fuzzyspec.EvaluationError, match=r"fires and gives 'avg' = inf \(not a finite number\)"):
        fis.evaluate(infinite)
    with pytest.raises(CEvaluationError) as exc:
        c.evaluate(infinite)
    assert (exc.value.kind, exc.value.name) == ("NOT_FINITE", "avg")


@needs_cc
def test_the_c_tipper_gives_mathworks_documented_tip():
    """evalfis(tipper, [2 1]) = 7.0169 in MathWorks' documentation; the C of builtin:tipper too."""
    from fuzzy_diag import rulebases

    fis = fuzzyspec.load(rulebases.resolve("builtin:tipper"))
    for precision in ("double", "float"):
        tip = CompiledSystem(fis, precision=precision).evaluate({"service": 2.0, "food": 1.0})["tip"]
        assert round(tip, 4) == 7.0169


@pytest.mark.skipif(CXX is None, reason="no C++ compiler: the check that the C is also C++ (Arduino sketches) needs one")
def test_every_norm_and_hedge_helper_is_also_cpp(tmp_path):
    for t_norm, s_norm in PAIRS:
        for precision in ("double", "float"):
            code = generate_c(fuzzyspec.load(with_operators(tmp_path, t_norm, s_norm)), precision=precision)  # type: ignore[arg-type]
            assert not cpp_errors(code, tmp_path), (t_norm, s_norm, precision)
