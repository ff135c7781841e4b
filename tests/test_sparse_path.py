"""The sparse batch path: only the rules that can fire at a point, the scalar path's bits."""

from pathlib import Path

import numpy as np
import pytest

import fuzzyspec
from fuzzy_diag.benchmarks.rule_grids import grid_file
from fuzzyspec import sparse_path

RULEBASES = sorted(p for p in (Path(__file__).parent.parent / "rulebases").glob("*.yaml") if not p.name.startswith("diagnostic_robot"))


def points(fis, n, seed):
    rng = np.random.default_rng(seed)
    x = {}
    for name in fis.input_names:
        r = fis.spec.inputs[name].range
        x[name] = rng.uniform(r.min - 1, r.max + 1, n)
        x[name][: n // 10] = np.round(x[name][: n // 10])  # on the corners too
    for name in fis.signal_names:
        x[name] = rng.uniform(-3, 3, n)
    return x


def assert_scalar_bits(fis, x, step=1):
    batch = fis.evaluate(x)
    n = len(next(iter(x.values())))
    for i in range(0, n, step):
        point = fis.evaluate({k: float(v[i]) for k, v in x.items()})
        for name in fis.output_names:
            assert point[name] == batch[name][i], (fis.name, name, i)


@pytest.mark.parametrize("path", RULEBASES, ids=lambda p: p.stem)
def test_every_shipped_rule_file_gives_the_scalar_bits(path, monkeypatch):
    fis = fuzzyspec.load(path)
    assert_scalar_bits(fis, points(fis, 1500, seed=3))
    # Which files take the sparse path by default is a cost decision (WORTH_IT), checked on the
    # synthetic grids below; here every file must give the scalar bits on either path.
    monkeypatch.setattr(sparse_path, "WORTH_IT", 1)  # the sparse path wherever it can be built
    forced = fuzzyspec.load(path)
    assert_scalar_bits(forced, points(forced, 1500, seed=4))
    assert (forced._batch_path.sparse is not None) == (len(forced.rules) >= 2)


@pytest.mark.parametrize("rules", [25, 729, 6561])
def test_synthetic_grids_give_the_scalar_bits_with_four_candidates_a_point(rules):
    per_input = round(rules ** 0.5)
    fis = fuzzyspec.loads(grid_file(per_input))
    assert len(fis.rules) == rules
    x = points(fis, 3000, seed=rules)
    assert_scalar_bits(fis, x, step=3 if rules > 1000 else 1)
    sparse = fis._batch_path.sparse
    if rules > 25:
        assert sparse is not None and sparse.rule.shape[0] == 4  # two terms per input can be non-zero


@pytest.mark.parametrize("options", [
    dict(circular=True, ors=True, weights=True),
    dict(circular=True, ors=True, and_op="min", or_op="probor"),
    dict(ors=True, weights=True, or_op="probor"),
    dict(mamdani=True, ors=True, circular=True),
    dict(mamdani=True, and_op="product", weights=True),
], ids=["circular-or-weights", "min-probor", "probor-weights", "mamdani-or", "mamdani-product"])
def test_or_lists_weights_wrapped_terms_expressions_and_mamdani(options):
    fis = fuzzyspec.loads(grid_file(12, **options))
    assert fis._batch_path is not None
    x = points(fis, 2000, seed=7)
    assert_scalar_bits(fis, x)
    assert fis._batch_path.sparse is not None
    dense = fis._batch_path.dense(fis._read(x)[0])
    sparse = fis._batch_path.sparse(fis._read(x)[0])
    for name in fis.output_names:
        assert np.array_equal(dense[name], sparse[name], equal_nan=True)


def test_a_file_too_large_for_its_cell_table_stays_on_the_dense_path(monkeypatch):
    monkeypatch.setattr(sparse_path, "MAX_TABLE_ENTRIES", 100)
    fis = fuzzyspec.loads(grid_file(12))
    x = points(fis, 200, seed=1)
    assert_scalar_bits(fis, x)
    assert fis._batch_path.sparse is None


def language_grid(and_op: str, or_op: str, method: str) -> str:
    """A 9 × 9 grid written in the rule language: hedges, NOT, rules as AND/OR trees."""
    rng = np.random.default_rng(11)
    templates = ["x0 is T{i} and x1 is T{j}", "x0 is very T{i} and x1 is somewhat T{j}",
                 "(x0 is T{i} or x1 is T{j}) and x0 is extremely T{k}", "x0 is T{i} and x1 is not T{j}",
                 "x0 is seldom T{i} or (x1 is T{j} and x0 is T{k})"]
    terms = "\n".join(f"      T{t}: {{shape: triangle, a: {t - 1}, b: {t}, c: {t + 1}}}" for t in range(9))
    rules = "\n".join(f'  - {{if: "{templates[(i + j) % 5].format(i=i, j=j, k=(i + 1) % 9)}", then: {{y: {rng.uniform(-9, 9):.4f}}}}}'
                      for i in range(9) for j in range(9))
    return f"""schema_version: 1
name: language_grid
type: takagi_sugeno
operators: {{and: {and_op}, or: {or_op}}}
on_no_rule_fired: {{action: default, value: 0}}
inputs:
  x0:
    range: {{min: 0, max: 8}}
    terms:
{terms}
  x1:
    range: {{min: 0, max: 8}}
    terms:
{terms}
outputs:
  y: {{defuzzifier: {{method: {method}}}}}
rules:
{rules}
"""


@pytest.mark.parametrize("and_op, or_op, method", [("product", "max", "weighted_average"), ("min", "probor", "weighted_sum"),
                                                   ("einstein", "bounded_sum", "weighted_average"),
                                                   ("hamacher", "einstein", "weighted_sum")])
def test_hedges_not_rule_trees_and_other_norms_give_the_scalar_bits(and_op, or_op, method, monkeypatch):
    monkeypatch.setattr(sparse_path, "WORTH_IT", 1)  # NOT lets a rule fire anywhere: force the sparse path
    fis = fuzzyspec.loads(language_grid(and_op, or_op, method))
    x = points(fis, 2000, seed=2)
    assert_scalar_bits(fis, x)
    assert fis._batch_path.sparse is not None
    assert {kind for kind, _ in fis._batch_path.sparse.derived} == {"hedge", "and", "or"}
