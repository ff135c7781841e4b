"""``fuzzy-diag codegen``: the C of a rule file against fuzzyspec, its API, its refusals.

Every generated file is built with ``-std=c99 -O2 -Wall -Wextra -Werror -pedantic``
(fuzzyspec.codegen.compiler.STRICT_FLAGS) and loaded through ctypes. The numbers are
compared point by point with ``FuzzySystem.evaluate`` (tests/codegen_points.py: range
ends, term corners, seams and no-rule-fired points among random ones); errors must be
the same errors.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

import fuzzyspec
from fuzzy_diag import rulebases
from fuzzy_diag.cli.main import app
from fuzzyspec.codegen import CodegenRefusal, generate_c
from fuzzyspec.codegen import context as codegen_context
from fuzzyspec.codegen import norms_c, shapes
from fuzzyspec.codegen.binding import CEvaluationError, CompiledSystem
from fuzzyspec.codegen.compiler import elf_section_sizes, have_compiler, object_file, section_sizes
from fuzzyspec.rules import Clause

from codegen_points import CXX, compare, cpp_errors, points

needs_cc = pytest.mark.skipif(not have_compiler(), reason="no C compiler on this machine (set $CC or install "
                                                          "gcc/clang): the generated C cannot be built here")
DATA = Path(__file__).parent / "data" / "codegen"
SHIPPED = [p for p in rulebases.rule_files() if "rulebases" not in fuzzyspec.read_document(p).data]  # not the hierarchy
EXAMPLES = rulebases.example_files()   # builtin:tipper, builtin:first_order_sugeno
SYNTHETIC = sorted(DATA.glob("*.yaml"))
# Float cannot promise what is discontinuous at float rounding: a singleton output term on
# the grid (hit or missed by the last bit of a grid point), and the maxima, which may move
# by one grid step where a point lies within float rounding of the maximum.
FLOAT_SKIP = ("centroid_curved", "bisector")
FLOAT_WITHIN = {"mom": 1 / 300, "som": 1 / 300, "lom": 1 / 300}
# Nor what has an unbounded slope: seldom near 1 turns a degree's float rounding (6e-8 below
# 1) into up to 1.2e-4 (test_codegen_language.py bounds it); the float run of that file reads
# extremely there instead.
FLOAT_VARIANTS = {"curved_ts": ("seldom cos", "extremely cos")}


def _check(path: Path, precision: str, n: int, folder: Path | None = None) -> dict:
    if precision == "float" and path.stem in FLOAT_VARIANTS and folder is not None:
        old, new = FLOAT_VARIANTS[path.stem]
        text = path.read_text()
        assert old in text
        path = folder / path.name
        path.write_text(text.replace(old, new))
    fis = fuzzyspec.load(path)
    compiled = CompiledSystem(fis, precision=precision)  # type: ignore[arg-type]
    if precision == "double":
        return compare(fis, compiled, points(fis, n), 1e-12)
    return compare(fis, compiled, points(fis, n, seam=1e-4), 1e-5, float_inputs=True, skip=FLOAT_SKIP,
                   within=FLOAT_WITHIN)


@needs_cc
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("path", SHIPPED + EXAMPLES, ids=lambda p: p.stem)
def test_every_shipped_rule_file_agrees_with_the_engine(path, precision):
    result = _check(path, precision, 10_000)
    assert result["worst"]  # every output was compared


@needs_cc
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("path", SYNTHETIC, ids=lambda p: p.stem)
def test_every_shape_operator_and_defuzzifier_agrees_with_the_engine(path, precision, tmp_path):
    _check(path, precision, 4_000, tmp_path)


@needs_cc
@pytest.mark.parametrize("path", [DATA / "every_shape_ts.yaml", DATA / "mamdani_grid.yaml", DATA / "curved_ts.yaml",
                                  rulebases.resolve("builtin:fault_azimuth")], ids=lambda p: p.stem)
def test_list_rules_as_arrays_agree_too(path, monkeypatch):
    """Beyond STRAIGHT_LIST_RULES the list-form rules become const arrays and a loop."""
    monkeypatch.setattr(codegen_context, "STRAIGHT_LIST_RULES", 0)
    fis = fuzzyspec.load(path)
    compiled = CompiledSystem(fis)
    assert "_rules[" in compiled.code.source
    compare(fis, compiled, points(fis, 2_000), 1e-12)


def test_the_points_reach_what_they_are_for():
    """No-rule-fired points, wrap seams and range ends are among the test points."""
    fis = fuzzyspec.load(DATA / "circular_ts.yaml")
    pts = points(fis, 4_000)
    silent = [p for p in pts if not fis.explain(p).outputs["gain"].fired]
    assert len(silent) > 100
    assert any(p["bearing"] == 180.0 for p in pts) and any(p["bearing"] == -540.0 for p in pts)
    azimuth = fuzzyspec.load(rulebases.resolve("builtin:fault_azimuth"))
    assert not azimuth.explain(points(azimuth, 1)[0]).outputs["theta_fault"].fired


# -- the API: error codes, hold, reset -----------------------------------------------------------
@needs_cc
def test_error_codes_name_the_input_and_the_output():
    fis = fuzzyspec.load(DATA / "mamdani_exact.yaml")
    c = CompiledSystem(fis)
    code, _ = c.call({"u": math.nan, "v": 0.5})
    assert (code & 15, code >> 4) == (1, 0)
    code, _ = c.call({"u": 0.5, "v": 1.5})
    assert (code & 15, code >> 4) == (2, 1)            # v is out of its range, and the file says error
    with pytest.raises(fuzzyspec.EvaluationError):
        fis.evaluate({"u": 0.5, "v": 0.0})             # no rule fires at v = 0: the engine raises
    with pytest.raises(CEvaluationError) as exc:
        c.evaluate({"u": 0.5, "v": 0.0})
    assert (exc.value.kind, exc.value.name) == ("NO_RULE_FIRED", "out")
    header = c.code.header
    for name in ("MAMDANI_EXACT_ERR_NAN 1", "MAMDANI_EXACT_ERR_OUT_OF_RANGE 2", "MAMDANI_EXACT_ERR_NO_RULE_FIRED 3",
                 "MAMDANI_EXACT_INDEX_v 1", "MAMDANI_EXACT_OUTPUT_out 0"):
        assert f"#define {name}" in header


@needs_cc
def test_an_infinite_circular_input_is_refused():
    c = CompiledSystem(fuzzyspec.load(DATA / "circular_ts.yaml"))
    code, _ = c.call({"bearing": math.inf, "turn": 10.0, "offset": 0.0})
    assert (code & 15, code >> 4) == (1, 0)


@needs_cc
def test_hold_keeps_the_value_in_the_outputs_struct():
    fis = fuzzyspec.load(DATA / "mamdani_sum.yaml")    # on_no_rule_fired: hold, value 0.3
    c = CompiledSystem(fis)
    silent = {"x": 1.0, "y": 0.0}                      # x = 1: no term of x holds
    assert c.evaluate(silent)["q"] == 0.3              # before anything fired: the value
    fired = c.evaluate({"x": -0.5, "y": -0.8})["q"]
    assert fired != 0.3
    assert c.evaluate(silent)["q"] == fired            # held
    c.reset()
    assert c.evaluate(silent)["q"] == 0.3


# -- what the files say ---------------------------------------------------------------------------
def test_the_header_names_the_file_its_hash_and_the_version():
    path = rulebases.resolve("builtin:navigation")
    code = generate_c(fuzzyspec.load(path))
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    for text in (code.header, code.source):
        assert "navigation.yaml" in text and digest in text and "fuzzy-diag 0.1.0" in text
    assert "int navigation_evaluate(const navigation_inputs *in, navigation_outputs *out);" in code.header


def _table(source: str, declaration: str) -> list[str]:
    return source.split(declaration)[1].split("};")[0].splitlines()


def test_table_1_is_a_commented_array_with_the_files_numbers():
    """A person finds Table 1 in the C: its front half as numbers, its 'fault behind' cells
    (expressions) as pointers to the expressions, each written out with the file's text."""
    path = rulebases.resolve("builtin:navigation")
    fis = fuzzyspec.load(path)
    source = generate_c(fis).source
    front = _table(source, "static const navigation_real navigation_table_1[3][5] = {")
    assert front[1].split() == ["/*", "Z", "SP", "SN", "MP", "MN", "*/"]   # the columns, named
    rows = [l for l in front if "delta_theta=" in l]
    # rows M and S hold beyond the table "Arrival"'s reach (issue 10, navigation.yaml)
    assert [l.split("*/")[0].strip(" /*") for l in rows] == ["delta_theta=L", "delta_theta=M, d_boundary=Open",
                                                             "delta_theta=S, d_boundary=Open"]
    first = [float(v) for v in rows[0].split("{")[1].split("}")[0].split(",")]
    c = fis.constants
    assert first == [0.0, c["L1"], -c["L1"], c["L2"], -c["L2"]]   # Table 1 row L: 0, ±L1, ±L2 (navigation.yaml)
    text = path.read_text()
    line = next(n for n, l in enumerate(text.splitlines(), 1) if "name: Table 1 (fault behind)" in l)
    assert f"/* Table 1 (fault behind) (navigation.yaml:{line}) -> steering [deg]." in source
    behind = _table(source, "static const navigation_real navigation_table_1_fault_behind[1][2] = {")
    assert behind[1].split() == ["/*", "HP", "HN", "*/"]
    slots = [int(v.split("]")[0]) for v in behind[2].split("e[")[1:]]
    reach = f"min(1, max(0, ({c['D_OPEN']:g} - d_boundary) / {c['D_OPEN'] - c['D_REACH']:g}))"
    behind_by = f"min(1, max(0, (abs(theta_fault) - 90) / {c['BEHIND_SPAN_DEG']:g}))"
    for slot, (sign, tie) in zip(slots, (("", "- 1"), ("-", "+ 1"))):   # HP's fault side +1, HN's -1
        computed = next(l for l in source.splitlines() if l.strip().startswith(f"e[{slot}] = "))
        keep = f"({c['K_KEEP']:g} * max(-1, min(1, steering_prev / {c['L6']:g})))"   # the turn under way
        expected = (f"side(({sign}1 + (((side({sign}{c['TIE_DEG']:g} - theta_boundary) {tie}) * {reach}) * {behind_by})) "
                    f"+ {keep}) * {c['L6']:g}")
        assert computed.endswith(f"/* {expected} */"), computed   # the file's expression, its constants filled in


def test_no_library_beyond_math_and_math_only_where_needed():
    from fuzzy_diag.benchmarks.reference_systems import mamdani9

    plain = generate_c(mamdani9(exact=True))
    assert "#include" not in plain.source.replace('#include "mamdani9.h"', "")
    for path in SHIPPED + EXAMPLES + SYNTHETIC:
        code = generate_c(fuzzyspec.load(path), precision="float")
        includes = [l for l in code.source.splitlines() + code.header.splitlines() if l.startswith("#include")]
        assert all(l.startswith(f'#include "{code.prefix}.h"') or l.startswith("#include <math.h>") for l in includes)
        for word in ("malloc", "printf", "static int held", "double "):
            assert word not in code.source, (path.name, word)   # float mode writes no double


def test_a_prefix_must_be_a_c_identifier():
    fis = fuzzyspec.load(rulebases.resolve("builtin:urgency"))
    assert generate_c(fis, prefix="urg").header_name == "urg.h"
    for bad in ("int", "1abc", "a-b"):
        with pytest.raises(ValueError, match="not a C identifier"):
            generate_c(fis, prefix=bad)


# -- refusals: what the generator does not know, located ------------------------------------------
def test_an_unknown_shape_is_refused_at_its_term(monkeypatch):
    monkeypatch.delitem(shapes.SHAPES, "gaussian")
    path = DATA / "every_shape_ts.yaml"
    with pytest.raises(CodegenRefusal) as exc:
        generate_c(fuzzyspec.load(path))
    line = next(n for n, l in enumerate(path.read_text().splitlines(), 1) if "gauss: {shape: gaussian" in l)
    assert f"every_shape_ts.yaml:{line}:" in str(exc.value) and "'gaussian'" in str(exc.value)


def test_an_unknown_clause_feature_is_refused_at_its_rule():
    @dataclasses.dataclass(frozen=True)
    class HedgedClause(Clause):
        hedge: str = ""

    path = DATA / "mamdani_exact.yaml"
    fis = fuzzyspec.load(path)
    rule = fis.rules[2]
    fis.rules = fis.rules[:2] + (dataclasses.replace(rule, clauses=(HedgedClause("u", ("lo",), hedge="very"),)),) + fis.rules[3:]
    with pytest.raises(CodegenRefusal, match=r"mamdani_exact\.yaml:\d+:\d+: codegen cannot emit the clause feature 'hedge'"):
        generate_c(fis)


@pytest.mark.parametrize("key, registry, name", [("and", norms_c.T_NORMS, "min"), ("or", norms_c.S_NORMS, "probor")])
def test_an_unknown_operator_is_refused_at_its_key(key, registry, name, monkeypatch):
    monkeypatch.delitem(registry, name)
    path = DATA / "every_shape_ts.yaml"
    line = next(n for n, l in enumerate(path.read_text().splitlines(), 1) if l.startswith("operators:"))
    word = "AND" if key == "and" else "OR"
    with pytest.raises(CodegenRefusal, match=rf"every_shape_ts\.yaml:{line}:\d+: codegen cannot emit the {word} operator '{name}'"):
        generate_c(fuzzyspec.load(path))


# -- sizes ------------------------------------------------------------------------------------------
@needs_cc
def test_the_elf_reader_agrees_with_size():
    import shutil

    code = generate_c(fuzzyspec.load(rulebases.resolve("builtin:navigation")))
    obj = object_file({code.header_name: code.header, code.source_name: code.source}, code.source_name)
    ours = elf_section_sizes(obj.read_bytes())
    assert ours["text"] > 1000
    if shutil.which("size"):
        assert ours == section_sizes(obj)


# -- the command --------------------------------------------------------------------------------------
def test_codegen_writes_header_and_source_and_never_overwrites(tmp_path):
    runner = CliRunner()
    out = tmp_path / "gen"
    result = runner.invoke(app, ["codegen", "builtin:urgency", "--to", "c", "-o", str(out), "--float", "--prefix", "urg"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["urg.c", "urg.h"]
    assert "typedef float urg_real;" in (out / "urg.h").read_text()
    (out / "urg.c").write_text("mine")
    again = runner.invoke(app, ["codegen", "builtin:urgency", "--to", "c", "-o", str(out), "--prefix", "urg"])
    assert again.exit_code == 1 and "exists; not overwriting it" in again.output
    assert (out / "urg.c").read_text() == "mine"
    forced = runner.invoke(app, ["codegen", "builtin:urgency", "--to", "c", "-o", str(out), "--prefix", "urg", "--force"])
    assert forced.exit_code == 0 and "typedef double urg_real;" in (out / "urg.h").read_text()


def test_codegen_refusals_and_bad_prefixes_are_one_line_and_exit_1(tmp_path, monkeypatch):
    runner = CliRunner()
    result = runner.invoke(app, ["codegen", "builtin:navigation", "--to", "c", "-o", str(tmp_path), "--prefix", "for"])
    assert result.exit_code == 1 and "not a C identifier" in result.output and len(result.output.strip().splitlines()) == 1
    monkeypatch.delitem(shapes.SHAPES, "power")
    result = runner.invoke(app, ["codegen", "builtin:fault_azimuth", "--to", "c", "-o", str(tmp_path)])
    assert result.exit_code == 1 and "fault_azimuth.yaml:" in result.output and "'power'" in result.output
    assert not list(tmp_path.iterdir())


@pytest.mark.skipif(CXX is None, reason="no C++ compiler: the check that the C is also C++ (Arduino sketches) needs one")
def test_the_generated_c_is_also_cpp(tmp_path):
    for path in SHIPPED + EXAMPLES + SYNTHETIC:
        for precision in ("double", "float"):
            code = generate_c(fuzzyspec.load(path), precision=precision)  # type: ignore[arg-type]
            assert not cpp_errors(code, tmp_path), (path.name, precision, cpp_errors(code, tmp_path))


def test_a_schema_field_the_generator_does_not_know_is_refused_not_ignored():
    """When the language grows (a new option on an output, say), the C must not silently leave it out."""
    from fuzzyspec import spec as spec_module

    class GrownOutput(spec_module.OutputSpec):
        smoothing: float = 0.0

    path = DATA / "every_shape_ts.yaml"
    fis = fuzzyspec.load(path)
    grown = GrownOutput(**fis.spec.outputs["z"].model_dump(by_alias=True), smoothing=0.5)
    fis.spec = fis.spec.model_copy(update={"outputs": {**fis.spec.outputs, "z": grown}})
    with pytest.raises(CodegenRefusal, match=r"every_shape_ts\.yaml:\d+:\d+: codegen cannot emit 'smoothing' yet"):
        generate_c(fis)
