"""The scalar fast path: one point in plain floats, compiled once per rule file.

Per call there is no numpy work for rule bases of ordinary size: memberships come from
per-term closures, rule strengths from precomputed flat index tables, and the T–S sums
are plain loops. Rule-heavy files (more than ``NUMPY_RULES`` rules) compute the
strengths with one numpy fancy index over the flat membership vector instead, which
is cheaper there than a Python loop over every rule.

The arithmetic is the batch path's, operation for operation and in the same order, so
for the piecewise-linear terms both give the same bits; the reference evaluator in
:mod:`fuzzyspec.inference` sums in rule order and agrees to rounding.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable, Mapping

import numpy as np

from .errors import EvaluationError
from .membership_kernels import input_reader, scalar_kernel, wrapped_scalar_kernel
from .rule_tables import RuleTables

if TYPE_CHECKING:  # pragma: no cover
    from .inference import FuzzySystem

# Above this many rules the strengths are computed with numpy (measured: the pure
# Python loop costs ~0.2 µs a rule, the numpy version ~10 µs flat).
NUMPY_RULES = 64


class ScalarPath:
    def __init__(self, fis: "FuzzySystem", tables: RuleTables):
        self.fis = fis
        self.tables = tables
        self.expected = fis.input_names + fis.signal_names
        self.clip_error = fis.spec.on_out_of_range == "error"
        self.readers = [self._reader(i) for i in fis._inputs]
        self.strengths = self._strength_function()
        self.outputs = [fis.output_plan(name) for name in fis.output_names]
        self.needs_env = any(plan.expressions for plan in self.outputs)

    # -- compile -----------------------------------------------------------------------
    def _reader(self, i) -> tuple[int, float, float, float | None, Callable[[float], list[float]]]:
        spec = i.spec
        period = spec.circular.period if spec.circular else None
        copies = list(i.copies) if period is not None else [(False, False)] * len(i.terms)
        read = input_reader(list(i.terms), period, copies)
        if read is None:
            kernels = [scalar_kernel(t) for t in i.terms]
            if period is not None:
                kernels = [wrapped_scalar_kernel(k, period, c) for k, c in zip(kernels, copies)]
            read = lambda v: [k(v) for k in kernels]  # noqa: E731
        return self.expected.index(i.name), spec.range.min, spec.range.max, period, read

    def _strength_function(self) -> Callable[[list[float]], list[float]]:
        t = self.tables
        use_min = self.fis.spec.and_operator == "min"
        weights = None if t.unweighted else list(t.weights)
        if len(t.rule_slots) > NUMPY_RULES:
            return _numpy_strengths(t, use_min, weights)
        # Padding with the 1.0 slot is exact for both product and min.
        padded = [tuple(row) for row in t.padded.tolist()]
        rule = _PADDED_AND[(padded and len(padded[0]), use_min)] if len(padded[0]) <= 4 else None
        if rule is None:
            return lambda m: [_and(m, s, use_min) for s in padded] if weights is None else \
                [_and(m, s, use_min) * w for s, w in zip(padded, weights)]
        if weights is None:
            return lambda m: rule(m, padded)
        return lambda m: [s * w for s, w in zip(rule(m, padded), weights)]

    # -- evaluate ----------------------------------------------------------------------
    def __call__(self, values: Mapping[str, float]) -> dict[str, float]:
        xs = self._read(values)
        m = self._memberships(xs)
        strengths = self.strengths(m)
        env = dict(zip(self.expected, xs)) if self.needs_env else None
        fis = self.fis
        out = {}
        for plan in self.outputs:
            value = plan.point(strengths, env)
            if value == value:  # fired (not NaN)
                fis._held[plan.name] = value
            else:
                value = fis._point_no_rule_fired(plan.name, env or dict(zip(self.expected, xs)))
            out[plan.name] = value
        return out

    def _read(self, values: Mapping[str, float]) -> list[float]:
        if len(values) != len(self.expected):
            self.fis._check_names(values)  # raises, naming the unknown or missing key
        try:
            xs = [float(values[k]) for k in self.expected]
        except KeyError:
            self.fis._check_names(values)
            raise
        except (TypeError, ValueError) as exc:
            raise EvaluationError(f"{self.fis.source}: inputs must be numbers ({exc})") from None
        for name, v in zip(self.expected, xs):
            if v != v:
                raise EvaluationError(f"{self.fis.source}: {name} is NaN")
        return xs

    def _memberships(self, xs: list[float]) -> list[float]:
        m: list[float] = []
        for position, lo, hi, period, read in self.readers:
            v = xs[position]
            if period is not None:
                v = (v - lo) % period + lo
                xs[position] = v
            elif v < lo or v > hi:
                if self.clip_error:
                    name = self.expected[position]
                    raise EvaluationError(f"{self.fis.source}: {name} = {v:g} is outside its range [{lo:g}, {hi:g}]")
                v = lo if v < lo else hi
                xs[position] = v
            m.extend(read(v))
        if self.tables.or_slots:
            probor = self.fis.spec.operators.or_ == "probor"
            m.extend([_or(m, slots, probor) for slots in self.tables.or_slots])
        m.append(1.0)
        return m


_PADDED_AND: dict[tuple[int, bool], Callable[[list[float], list], list[float]]] = {
    (1, False): lambda m, rows: [m[a] for (a,) in rows],
    (2, False): lambda m, rows: [m[a] * m[b] for a, b in rows],
    (3, False): lambda m, rows: [m[a] * m[b] * m[c] for a, b, c in rows],
    (4, False): lambda m, rows: [m[a] * m[b] * m[c] * m[d] for a, b, c, d in rows],
    (1, True): lambda m, rows: [m[a] for (a,) in rows],
    (2, True): lambda m, rows: [min(m[a], m[b]) for a, b in rows],
    (3, True): lambda m, rows: [min(m[a], m[b], m[c]) for a, b, c in rows],
    (4, True): lambda m, rows: [min(m[a], m[b], m[c], m[d]) for a, b, c, d in rows],
}


def _and(m: list[float], slots: tuple[int, ...], use_min: bool) -> float:
    w = 1.0
    for s in slots:
        w = min(w, m[s]) if use_min else w * m[s]
    return w


def _or(m: list[float], slots: tuple[int, ...], probor: bool) -> float:
    degree = m[slots[0]]
    for s in slots[1:]:
        degree = degree + m[s] - degree * m[s] if probor else max(degree, m[s])
    return degree


def _numpy_strengths(t: RuleTables, use_min: bool, weights: list[float] | None) -> Callable[[list[float]], list[float]]:
    columns = [t.padded[:, j].copy() for j in range(t.padded.shape[1])]
    w = None if weights is None else np.array(weights)

    def strengths(m: list[float]) -> list[float]:
        flat = np.array(m)
        s = flat[columns[0]]
        for c in columns[1:]:
            if use_min:
                np.minimum(s, flat[c], out=s)
            else:
                s *= flat[c]
        if w is not None:
            s *= w
        return s.tolist()

    return strengths
