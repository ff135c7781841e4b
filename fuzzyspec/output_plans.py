"""How one output is computed from rule strengths, for one point and for a batch.

A plan holds everything about one output that can be worked out at load time (which
rules give it, their constant consequents, the Mamdani term of each rule, the sampled
universe or the exact-centroid tables). Its ``point`` and ``batch`` methods do the same
arithmetic in the same order, so the scalar and batch fast paths agree bit for bit
wherever the consequents are constants. Both return NaN where no rule fired; the
caller applies the file's no-rule-fired choice.
"""

from __future__ import annotations

import math
import sys
from functools import reduce
from operator import add, mul
from typing import Mapping, Sequence

import numpy as np

from .defuzzifiers import DEFUZZIFIERS
from .exact_centroid import ExactCentroid
from .grid_centroid import GridCentroid
from .expression_kernels import compile_expression
from .finite import (NotFinite, check_outputs, consequent_problem, empty_set_problem, finite_consequents,
                     overflow_problem, strength_problem)

if sys.version_info < (3, 12):
    _sequential_sum = sum  # left to right in doubles, like numpy's reduction over the rule axis
else:  # sum() compensates from 3.12 on, which would no longer match the batch path bit for bit
    def _sequential_sum(values) -> float:
        return reduce(add, values)
from .expressions import BoundExpression


def _weighted_sum(w: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Σ_r w[r] c[r] over the rule axis, rule after rule (the scalar path's order), in one
    pass without the (rules × points) product; ``c`` is (rules, 1) or (rules, points)."""
    if c.shape[1] == 1:
        return np.einsum("rb,r->b", w, c[:, 0])
    return np.einsum("rb,rb->b", w, c)


class TakagiSugenoPlan:
    def __init__(self, name: str, rows: list[int], consequents: list[BoundExpression], n_rules: int,
                 circular_period: float | None, clip: tuple[float, float] | None, *, weighted_sum: bool = False,
                 labels: Sequence[str] | None = None):
        self.name = name
        # By rule index: how an error names the rule (fuzzyspec.finite).
        self.labels = list(labels) if labels is not None else [f"rule {k + 1}" for k in range(n_rules)]
        self.rule_of = np.array(rows, dtype=np.intp)[:, None]
        # Σ w·z without dividing by Σ w (fuzzylite's WeightedSum, MATLAB's wtsum).
        self.weighted_sum = weighted_sum
        self.rows = rows
        self.all_rules = rows == list(range(n_rules))
        self.clip = clip
        self.turn = 2.0 * math.pi / circular_period if circular_period else None
        constants = [e.constant_value if e.constant_value is not None else 0.0 for e in consequents]
        # Table cells repeat the same expression: each distinct one is evaluated once a call.
        distinct: dict = {}
        self.expressions = [(j, distinct.setdefault(e.node, len(distinct)))
                            for j, e in enumerate(consequents) if e.constant_value is None]
        self.trees = [BoundExpression(node, frozenset(), None) for node in distinct]
        self.kernels = [compile_expression(node) for node in distinct]
        self.constants = constants
        if self.turn is not None:
            self.sin = [math.sin(c * self.turn) for c in constants]
            self.cos = [math.cos(c * self.turn) for c in constants]
        self.column = np.array(constants)[:, None]
        # By rule index (what the scalar path hands over: the rules that fired).
        self.rule_mask = sum(1 << k for k in rows)
        self.rows_list = list(rows)
        self.constant_of = [0.0] * n_rules
        self.expression_of = [-1] * n_rules
        for j, k in enumerate(rows):
            self.constant_of[k] = constants[j]
        for j, e in self.expressions:
            self.expression_of[rows[j]] = e
        if self.turn is not None:
            self.sin_of, self.cos_of = [0.0] * n_rules, [0.0] * n_rules
            for j, k in enumerate(rows):
                self.sin_of[k], self.cos_of[k] = self.sin[j], self.cos[j]

    # -- one point ---------------------------------------------------------------------
    def point(self, rules: Sequence[int], strengths: Sequence[float], env: Mapping[str, float] | None) -> float:
        """``rules``: this output's rules that can fire, ascending; ``strengths`` theirs."""
        if not rules:
            return math.nan
        if self.turn is not None:
            return self._point_circular(rules, strengths, env)
        c = self.constants if self.dense_is(rules) else list(map(self.constant_of.__getitem__, rules))
        if self.expressions:
            c = list(c)
            self._fill_expressions(rules, strengths, c, env, lambda v: v)
        total = _sequential_sum(strengths)
        if not total > 0.0:
            if total != total:
                raise self._nan_strength(rules, strengths)
            return math.nan
        value = _sequential_sum(map(mul, strengths, c))
        if value - value != 0.0:  # inf or NaN: the consequents are finite, so the sum overflowed
            raise overflow_problem(self.name)
        if not self.weighted_sum:
            value /= total
        if self.clip is not None:
            lo, hi = self.clip
            value = lo if value < lo else (hi if value > hi else value)
        return value

    def dense_is(self, rules: Sequence[int]) -> bool:
        """Whether ``rules`` (a subset of this output's, ascending) are all of them."""
        return len(rules) == len(self.rows_list)

    def _fill_expressions(self, rules: Sequence[int], strengths: Sequence[float], c: list, env, transform) -> None:
        """Replace the entries of expression consequents by their values (each once). A value
        that is not finite is an error where its rule fires and contributes nothing where it
        does not (the 0 put in its place adds an exact zero, as the batch path's)."""
        done: dict[int, float] = {}
        raw: dict[int, float] = {}
        for n, k in enumerate(rules):
            e = self.expression_of[k]
            if e >= 0:
                if e not in done:
                    raw[e] = v = self.kernels[e](env)  # type: ignore[arg-type]
                    try:
                        done[e] = transform(v) if v - v == 0.0 else math.nan
                    except ValueError:  # math.sin of an angle that overflowed (numpy's gives NaN)
                        done[e] = math.nan
                if done[e] != done[e]:
                    if strengths[n] != 0.0:
                        raise consequent_problem(self.labels[k], self.name, raw[e])
                    c[n] = transform(0.0)
                else:
                    c[n] = done[e]

    def _nan_strength(self, rules: Sequence[int], strengths: Sequence[float]) -> NotFinite:
        return strength_problem(next(self.labels[k] for k, w in zip(rules, strengths) if w != w))

    def _point_circular(self, rules: Sequence[int], strengths: Sequence[float], env) -> float:
        turn = self.turn
        sin = list(map(self.sin_of.__getitem__, rules))
        cos = list(map(self.cos_of.__getitem__, rules))
        if self.expressions:
            self._fill_expressions(rules, strengths, sin, env, lambda v: math.sin(v * turn))
            self._fill_expressions(rules, strengths, cos, env, lambda v: math.cos(v * turn))
        total = _sequential_sum(strengths)
        if not total > 0.0:
            if total != total:
                raise self._nan_strength(rules, strengths)
            return math.nan
        ys = _sequential_sum(map(mul, strengths, sin))
        xs = _sequential_sum(map(mul, strengths, cos))
        return float(np.arctan2(ys, xs)) / turn  # numpy's, as the batch: math.atan2 rounds apart  # type: ignore[operator]

    # -- a batch -----------------------------------------------------------------------
    def batch(self, strengths: np.ndarray, env: Mapping[str, np.ndarray]) -> np.ndarray:
        """``strengths`` (n_rules, B) → values (B,), NaN where no rule fired."""
        w = strengths if self.all_rules else strengths[self.rows]
        total = w.sum(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            if self.turn is not None:
                consequents = self._consequents(np.array(self.constants)[:, None], env, w.shape[1], w)
                angles = consequents * self.turn
                sin = np.array(self.sin)[:, None] if not self.expressions else np.sin(angles)
                cos = np.array(self.cos)[:, None] if not self.expressions else np.cos(angles)
                value = np.arctan2(_weighted_sum(w, sin), _weighted_sum(w, cos))
                value /= self.turn
            else:
                value = _weighted_sum(w, self._consequents(self.column, env, w.shape[1], w))
                if not self.weighted_sum:
                    value /= total
        return self.finish(value, total, w, self.rule_of)

    def finish(self, value: np.ndarray, total: np.ndarray, w: np.ndarray, rule_of: np.ndarray) -> np.ndarray:
        """NaN where no rule fired (Σ w = 0), then the output range's clip; in place. A NaN
        strength or a value that is not finite where rules fired is :class:`NotFinite`."""
        if not np.isfinite(value).all():
            check_outputs(value, total, self.name, w, rule_of, self.labels)
        fired = total > 0.0
        if not fired.all():
            value[~fired] = np.nan
        if self.clip is not None:
            np.maximum(value, self.clip[0], out=value)
            np.minimum(value, self.clip[1], out=value)
        return value

    def _consequents(self, column: np.ndarray, env: Mapping[str, np.ndarray], n: int, w: np.ndarray) -> np.ndarray:
        if not self.expressions:
            return column
        c = np.repeat(column, n, axis=1)
        results = [tree(env) for tree in self.trees]
        for j, e in self.expressions:
            c[j] = results[e]
        return finite_consequents(c, w, self.rule_of, self.labels, self.name)


class MamdaniPlan:
    def __init__(self, name: str, rows: list[int], term_of_rule: list[int], n_terms: int,
                 universe: np.ndarray, term_mu: np.ndarray, method: str, implication: str,
                 aggregation: str, exact: ExactCentroid | None, labels: Sequence[str] | None = None):
        self.name = name
        self.labels = list(labels) if labels is not None else [f"rule {k + 1}" for k in range(max(rows, default=-1) + 1)]
        self.rows = rows
        self.term_of_rule = term_of_rule
        self.pairs = list(zip(rows, term_of_rule))
        self.n_terms = n_terms
        self.rows_of_term = [[k for k, t in self.pairs if t == term] for term in range(n_terms)]
        self.universe = universe
        self.term_mu = term_mu
        self.rule_mu = term_mu[term_of_rule]
        self.defuzzify = DEFUZZIFIERS[method]
        self.implication_min = implication == "min"
        self.aggregation_max = aggregation == "max"
        self.aggregation = aggregation
        self.exact = exact
        self.rule_mask = sum(1 << k for k in rows)
        self.term_of = {k: t for k, t in self.pairs}
        self.row_of = {k: n for n, k in enumerate(rows)}
        self.grid = None
        if exact is None and method == "centroid" and self.implication_min and self.aggregation_max:
            grid = GridCentroid(universe, term_mu)
            self.grid = grid if grid.usable else None
        self.expressions: list = []

    def point(self, rules: Sequence[int], strengths: Sequence[float], env: Mapping[str, float] | None) -> float:
        """``rules``: this output's rules that can fire, ascending; ``strengths`` theirs."""
        total = sum(strengths)
        if total != total:
            raise strength_problem(next(self.labels[k] for k, w in zip(rules, strengths) if w != w))
        if not self.aggregation_max:
            alpha = np.zeros(len(self.rows))
            for k, w in zip(rules, strengths):
                alpha[self.row_of[k]] = w
            sets = np.minimum(alpha[:, None], self.rule_mu) if self.implication_min else alpha[:, None] * self.rule_mu
            if not alpha.sum() > 0.0:
                return math.nan
            return self._defuzzified(float(self.defuzzify(self.universe, self._combine(sets))))
        levels = [0.0] * self.n_terms
        for t, w in zip(map(self.term_of.__getitem__, rules), strengths):
            if w > levels[t]:
                levels[t] = w
        if not max(levels) > 0.0:
            return math.nan
        if self.exact is not None:
            return self._defuzzified(self.exact.scalar(levels))
        if self.grid is not None:
            return self._defuzzified(self.grid.scalar(levels))
        alpha = np.array(levels)[:, None]
        sets = np.minimum(alpha, self.term_mu) if self.implication_min else alpha * self.term_mu
        return self._defuzzified(float(self.defuzzify(self.universe, sets.max(axis=0))))

    def _defuzzified(self, value: float, column: int | None = None) -> float:
        """``value`` where rules fired: NaN there means the set they leave is empty on the grid."""
        if value - value != 0.0:
            raise empty_set_problem(self.name, column)
        return value

    def levels(self, strengths: np.ndarray) -> np.ndarray:
        """(n_terms, B): the strongest firing of the rules that conclude each term."""
        alpha = np.zeros((self.n_terms, strengths.shape[1]))
        for t, rows in enumerate(self.rows_of_term):
            if rows:
                alpha[t] = strengths[rows].max(axis=0)
        return alpha

    def batch(self, strengths: np.ndarray, env: Mapping[str, np.ndarray]) -> np.ndarray:
        mine = strengths[self.rows]
        if np.isnan(mine).any():
            row, column = (int(i[0]) for i in np.nonzero(np.isnan(mine)))
            raise strength_problem(self.labels[self.rows[row]], column)
        if not self.aggregation_max:
            values = self._gridded_sum(mine)
            fired = mine.sum(axis=0) > 0.0
            self._check_fired(values, fired)
            values[~fired] = np.nan
            return values
        return self.batch_levels(self.levels(strengths))

    def batch_levels(self, alpha: np.ndarray) -> np.ndarray:
        """Max aggregation from the terms' levels (n_terms, B), NaN where none is above 0."""
        if np.isnan(alpha).any():  # (the sparse path's levels: the dense path checked its strengths)
            raise strength_problem(f"a rule concluding '{self.name}'", int(np.nonzero(np.isnan(alpha))[1][0]))
        fired = alpha.max(axis=0) > 0.0
        if self.exact is not None:
            values = self.exact.batch(alpha)
        elif self.grid is not None:
            values = self.grid.batch(alpha)
        else:
            values = self._gridded_max(alpha)
        self._check_fired(values, fired)
        values[~fired] = np.nan
        return values

    def _check_fired(self, values: np.ndarray, fired: np.ndarray) -> None:
        bad = fired & ~np.isfinite(values)
        if bad.any():
            raise empty_set_problem(self.name, int(np.nonzero(bad)[0][0]))

    def _gridded_max(self, alpha: np.ndarray) -> np.ndarray:
        aggregated = np.zeros((alpha.shape[1], self.universe.size))
        for t in range(self.n_terms):
            level = alpha[t][:, None]
            np.maximum(aggregated, np.minimum(level, self.term_mu[t]) if self.implication_min else level * self.term_mu[t],
                       out=aggregated)
        return self.defuzzify(self.universe, aggregated)

    def _combine(self, sets: np.ndarray) -> np.ndarray:
        """Aggregate implied sets (rules first): bounded sum, or probor."""
        if self.aggregation == "probor":
            return 1.0 - np.prod(1.0 - sets, axis=0)
        return np.minimum(sets.sum(axis=0), 1.0)

    def _gridded_sum(self, alpha: np.ndarray) -> np.ndarray:
        """sum or probor aggregation, rule by rule (rules that share a term count twice)."""
        probor = self.aggregation == "probor"
        total = np.zeros((alpha.shape[1], self.universe.size))
        for r in range(alpha.shape[0]):
            level = alpha[r][:, None]
            implied = np.minimum(level, self.rule_mu[r]) if self.implication_min else level * self.rule_mu[r]
            if probor:
                total += implied - total * implied
            else:
                total += implied
        return self.defuzzify(self.universe, total if probor else np.minimum(total, 1.0))
