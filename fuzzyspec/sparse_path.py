"""The sparse batch path: per point, only the rules that can fire.

A straight-sided term is non-zero on a few of its input's *elementary intervals*
(between consecutive term corners), so a point's interval on every input — its
*cell* — fixes the terms that can be non-zero there and, through the rule tables'
bitmasks, the rules that can fire: in a grid of rules, 2^inputs of them whatever the
rule count. At load time every cell gets its candidate rules in ascending order and,
for each of their clauses, where its degree will be; at evaluation a point reads its
interval per input (one bisection), the few degrees there, and multiplies and sums
only its candidates. The cost per point follows the number of rules that can fire,
not the number of rules.

Same bits as the scalar path (:mod:`fuzzyspec.scalar_path`): the degrees are the
interval readers' arithmetic (:func:`fuzzyspec.membership_kernels.input_reader`); the
derived slots (hedged labels, OR lists, rules written as trees) are folded as the dense
path folds them, a term that cannot be non-zero in the cell read as the exact 0 it is
there; t-norms run in each rule's clause order and sums over the candidates in
ascending rule order, one rule after another; a candidate that does not fire at the
point adds exact zeros. Inputs with curved terms count all their terms as active,
read by the batch path's kernels.

Used when the rule file has many more rules than candidates per cell and its cell
table is small (see :func:`build_sparse_path`); otherwise the dense path runs.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Mapping

import numpy as np

from .finite import NotFinite, finite_consequents
from .membership_kernels import _segments, array_kernel, wrapped_array_kernel
from .norms import S_NORM_ARRAYS, T_NORM_ARRAYS, hedged_array
from .output_plans import MamdaniPlan, TakagiSugenoPlan
from .rule_tables import RuleTables
from .scalar_path import _bits

if TYPE_CHECKING:  # pragma: no cover
    from .inference import FuzzySystem

MAX_TABLE_ENTRIES = 4_000_000   # cells × candidates × clauses; beyond this the dense path runs
WORTH_IT = 8                    # sparse when a cell's candidates are at most 1/WORTH_IT of the rules
                                # (measured: at 1/6 of them, as static_avoidance, the dense path is faster)
_CHUNK = 4096


class _InputReader:
    """One input's elementary intervals and, per interval, its active terms' pieces."""

    def __init__(self, i, period: float | None):
        self.name = i.name
        self.n_terms = len(i.terms)
        segments = [_segments(t) for t in i.terms]
        self.dense = any(s is None for s in segments)
        if self.dense:  # curved terms: every term counts, read by the batch kernels
            kernels = [array_kernel(t) for t in i.terms]
            if period is not None:
                kernels = [wrapped_array_kernel(k, period, c) for k, c in zip(kernels, i.copies)]
            self.kernels = kernels
            self.cuts = [-math.inf]
            self.active = [list(range(self.n_terms))]
            self.width = self.n_terms
            return
        copies = list(i.copies) if period is not None else [(False, False)] * self.n_terms
        pieces = []  # (start, end, term, kind, shift, corner, width), as input_reader builds them
        for term, (segs, (up, down)) in enumerate(zip(segments, copies)):
            for shift in [0.0] + ([period] if up else []) + ([-period] if down else []):
                pieces.extend((s - shift, e - shift, term, kind, shift, corner, width) for s, e, kind, corner, width in segs)
        self.cuts = sorted({-math.inf} | {p for piece in pieces for p in piece[:2] if math.isfinite(p)})
        bounds = list(zip(self.cuts, self.cuts[1:] + [math.inf]))
        per_interval = [[p for p in pieces if p[0] <= lo and hi <= p[1]] for lo, hi in bounds]
        self.active = [sorted({p[2] for p in here}) for here in per_interval]
        self.width = max(len(a) for a in self.active)
        depth = max([sum(1 for p in here if p[2] == t) for here in per_interval for t in {p[2] for p in here}] + [1])
        n, c = len(bounds), max(self.width, 1)
        # v = base + sign · (((x + shift) − corner) / width): a rise (sign 1), a fall (sign −1,
        # (corner − x)/w is −((x − corner)/w) exactly) or a plateau (base 1, sign 0); a term with
        # several pieces here (wrapped copies) takes their largest, at least 0, as the reader does.
        self.base, self.sign = np.zeros((depth, n, c)), np.zeros((depth, n, c))
        self.shift, self.corner, self.span = np.zeros((depth, n, c)), np.zeros((depth, n, c)), np.ones((depth, n, c))
        for u, here in enumerate(per_interval):
            for j, term in enumerate(self.active[u]):
                for q, (_, _, _, kind, shift, corner, width) in enumerate(p for p in here if p[2] == term):
                    self.shift[q, u, j], self.corner[q, u, j], self.span[q, u, j] = shift, corner, width
                    if kind == 0:
                        self.base[q, u, j] = 1.0
                    else:
                        self.sign[q, u, j] = 1.0 if kind == 1 else -1.0
        self.shifted = bool(np.any(self.shift != 0.0))
        self.depth, self.columns = depth, c
        # one table, a row per (parameter, piece, place), a column per interval: one gather a point
        rows = [self.base, self.sign, self.corner, self.span] + ([self.shift] if self.shifted else [])
        self.table = np.ascontiguousarray(np.stack([r.transpose(0, 2, 1) for r in rows]).reshape(-1, n))
        self.cut_array = np.array(self.cuts[1:])

    def read(self, x: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Degrees of the active terms into ``out`` (width, B); returns each point's interval."""
        if self.dense:
            for t, kernel in enumerate(self.kernels):
                kernel(x, out[t])
            return np.zeros(x.shape, dtype=np.intp)
        u = np.searchsorted(self.cut_array, x, side="right")  # = bisect_right(cuts, x) − 1
        p = np.take(self.table, u, axis=1).reshape(-1, self.depth, self.columns, x.size)
        y = x + p[4] if self.shifted else x
        values = p[0] + p[1] * ((y - p[2]) / p[3])
        np.maximum(values.max(axis=0) if self.depth > 1 else values[0], 0.0, out=out[:self.width])
        return u


class SparsePath:
    """Built by :func:`build_sparse_path` once its cell table is known to be small."""

    def __init__(self, fis: "FuzzySystem", tables: RuleTables, readers: list[_InputReader],
                 candidates: list[list[int]], outputs: list):
        self.readers = readers
        self.and_name = fis.spec.and_operator
        self.t_norm = T_NORM_ARRAYS[self.and_name]
        self.s_norm = S_NORM_ARRAYS[fis.spec.operators.or_]
        self.hedges = {hedges: hedged_array(hedges) for kind, hedges, _ in tables.derived if kind == "hedge"}
        self.derived = [(kind, hedges) for kind, hedges, _ in tables.derived]
        self.weights = None if tables.unweighted else np.array(tables.weights + (0.0,))
        # the active vector: each input's active degrees, 0, 1, then the derived slots in order
        self.offsets = np.cumsum([0] + [r.width for r in readers])
        self.zero = int(self.offsets[-1])
        self.one = self.zero + 1
        self.derived_base = self.one + 1
        self.n_slots = self.derived_base + len(tables.derived)
        shape = [len(r.cuts) for r in readers]
        self.strides = np.cumprod([1] + shape[:0:-1])[::-1].astype(np.intp)
        self._tables(tables, shape, candidates)
        self.outputs = [(plan, _RuleColumns(plan, len(tables.rule_slots))) for plan in outputs]

    def _tables(self, tables: RuleTables, shape: list[int], candidates: list[list[int]]) -> None:
        """Per cell: candidate rules (ascending, padded with the dummy rule n_rules), where
        each of their clauses reads its degree, and where each derived slot's operands are
        (a term not active in the cell reads the 0 slot: its degree there is exactly 0)."""
        n_cells, n_rules, width = len(candidates), len(tables.rule_slots), tables.padded.shape[1]
        f = max([len(c) for c in candidates] + [1])
        rule = np.full((n_cells, f), n_rules, dtype=np.intp)
        for cell, rules in enumerate(candidates):
            rule[cell, :len(rules)] = rules
        intervals = np.stack(np.unravel_index(np.arange(n_cells), shape), axis=1)  # (cells, inputs)
        # position[cell, slot]: where table slot `slot` sits in the active vector of the cell
        position = np.empty((n_cells, tables.n_slots), dtype=np.intp)
        for p, r in enumerate(self.readers):
            lookup = np.full((len(r.cuts), r.n_terms), self.zero, dtype=np.intp)
            for u, active in enumerate(r.active):
                lookup[u, active] = int(self.offsets[p]) + np.arange(len(active))
            first = tables.term_offsets[p]
            position[:, first:first + r.n_terms] = lookup[intervals[:, p]]
        position[:, tables.one_slot] = self.one
        position[:, tables.first_derived:] = self.derived_base + np.arange(len(tables.derived))
        padded = np.vstack([tables.padded, np.full((1, width), tables.one_slot)])  # the dummy rule's row
        cells = np.arange(n_cells)[:, None, None]
        clause = position[cells, padded[rule]]                                  # (cells, F, J)
        clause[:, :, 0][rule == n_rules] = self.zero                            # dummy: strength 0
        # laid out (..., cells) so that a batch reads them with one np.take along the last axis
        self.rule = np.ascontiguousarray(rule.T)                                  # (F, cells)
        self.clause = np.ascontiguousarray(clause.transpose(2, 1, 0))             # (J, F, cells)
        self.operands = [np.ascontiguousarray(position[:, list(slots)].T) for _, _, slots in tables.derived]

    # -- evaluation --------------------------------------------------------------------------
    def __call__(self, x: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        shape = next(iter(x.values())).shape
        flat = {k: np.ascontiguousarray(v, dtype=float).reshape(-1) for k, v in x.items()}
        n = next(iter(flat.values())).size
        out = {plan.name: np.empty(n) for plan, _ in self.outputs}
        for start in range(0, n, _CHUNK):
            part = {k: v[start:start + _CHUNK] for k, v in flat.items()}
            rules, strengths = self.strengths(part)
            for plan, columns in self.outputs:
                try:
                    out[plan.name][start:start + _CHUNK] = _output(plan, columns, rules, strengths, part)
                except NotFinite as exc:
                    raise exc.shifted(start) from None
        return {k: v.reshape(shape) for k, v in out.items()}

    def strengths(self, part: Mapping[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """Each point's candidate rules and their strengths, (candidates, B), ascending rule order."""
        b = next(iter(part.values())).size
        active = np.empty((self.n_slots, b))
        cell = np.zeros(b, dtype=np.intp)
        for r, offset, stride in zip(self.readers, self.offsets, self.strides):
            u = r.read(part[r.name], active[offset:offset + r.width])
            if stride and len(r.cuts) > 1:
                cell += u * stride
        active[self.zero] = 0.0
        active[self.one] = 1.0
        flat = active.reshape(-1)
        points = np.arange(b)

        def gather(positions: np.ndarray) -> np.ndarray:   # active[positions[..., p], p]
            positions = positions * b
            positions += points
            return np.take(flat, positions)

        for j, ((kind, hedges), operands) in enumerate(zip(self.derived, self.operands)):
            places = np.take(operands, cell, axis=1)                # (operands, B)
            if kind == "hedge":
                degree = self.hedges[hedges](gather(places[0]))
            else:
                norm = self.t_norm if kind == "and" else self.s_norm
                degree = gather(places[0])
                for k in range(1, places.shape[0]):
                    degree = norm(degree, gather(places[k]))
            active[self.derived_base + j] = degree
        rules = np.take(self.rule, cell, axis=1)                    # (F, B)
        clause = np.take(self.clause, cell, axis=2)                 # (J, F, B)
        s = gather(clause[0])
        for j in range(1, clause.shape[0]):
            m = gather(clause[j])
            if self.and_name == "min":
                np.minimum(s, m, out=s)
            elif self.and_name == "product":
                s *= m
            else:
                s = self.t_norm(s, m)
        if self.weights is not None:
            s *= np.take(self.weights, rules)
        return rules, s


class _RuleColumns:
    """One output's data by rule index, with the dummy candidate (index n_rules) last."""

    def __init__(self, plan, n_rules: int):
        if isinstance(plan, MamdaniPlan):
            self.term = np.full(n_rules + 1, -1)
            for k, t in plan.pairs:
                self.term[k] = t
            return
        self.member = np.zeros(n_rules + 1, dtype=bool)
        self.member[plan.rows] = True
        self.constant = np.array(plan.constant_of + [0.0])
        self.expression = np.array(plan.expression_of + [-1])
        if plan.turn is not None:
            self.sin, self.cos = np.array(plan.sin_of + [0.0]), np.array(plan.cos_of + [0.0])


def _output(plan, columns: _RuleColumns, rules: np.ndarray, w: np.ndarray, env: Mapping[str, np.ndarray]) -> np.ndarray:
    if isinstance(plan, MamdaniPlan):
        term = columns.term[rules]
        levels = np.zeros((plan.n_terms, w.shape[1]))
        for t in range(plan.n_terms):
            levels[t] = np.where(term == t, w, 0.0).max(axis=0)
        return plan.batch_levels(levels)
    w = np.where(columns.member[rules], w, 0.0)
    expression = columns.expression[rules] if plan.expressions else None
    values = [tree(env) for tree in plan.trees] if plan.expressions else []
    total = _sum(w)
    with np.errstate(invalid="ignore", divide="ignore"):
        if plan.turn is not None:
            sin, cos = columns.sin[rules], columns.cos[rules]
            if expression is not None:
                angles = _finite_fill(plan, columns.constant[rules], expression, values, w, rules) * plan.turn
                mine = expression >= 0
                sin = np.where(mine, np.sin(angles), sin)
                cos = np.where(mine, np.cos(angles), cos)
            value = np.arctan2(_sum(w * sin), _sum(w * cos))
            value /= plan.turn
        else:
            c = columns.constant[rules]
            if expression is not None:
                c = _finite_fill(plan, c, expression, values, w, rules)
            value = _sum(w * c)
            if not plan.weighted_sum:
                value /= total
    return plan.finish(value, total, w, rules)


def _finite_fill(plan, c: np.ndarray, expression: np.ndarray, values: list, w: np.ndarray, rules: np.ndarray) -> np.ndarray:
    """The candidates' consequents, each finite where its rule fires (fuzzyspec.finite)."""
    return finite_consequents(_fill(c, expression, values), w, rules, plan.labels, plan.name)


def _fill(c: np.ndarray, expression: np.ndarray, values: list) -> np.ndarray:
    """``c`` with the entries of expression consequents replaced by their values."""
    c = c.copy()
    for e, v in enumerate(values):
        mine = expression == e
        if mine.any():
            c[mine] = np.broadcast_to(np.asarray(v, dtype=float), c.shape[1:])[np.nonzero(mine)[1]]
    return c


def _sum(v: np.ndarray) -> np.ndarray:
    """Σ over the candidate axis, one row after another (the scalar path's order)."""
    total = v[0].copy()
    for row in v[1:]:
        total += row
    return total


def build_sparse_path(fis: "FuzzySystem", tables: RuleTables, outputs: list) -> SparsePath | None:
    """The sparse path for ``fis`` where it pays: a cell holds at most 1/WORTH_IT of the
    rules as candidates and the cell table stays under MAX_TABLE_ENTRIES; None otherwise."""
    n_rules = len(tables.rule_slots)
    if n_rules < 2 * WORTH_IT or any(isinstance(p, MamdaniPlan) and not p.aggregation_max for p in outputs):
        return None
    readers = [_InputReader(i, i.spec.circular.period if i.spec.circular else None) for i in fis._inputs]
    shape = [len(r.cuts) for r in readers]
    cells = math.prod(shape)
    width = tables.padded.shape[1]
    if cells * width > MAX_TABLE_ENTRIES:
        return None
    # per input and interval, the rules that can fire there; a cell's candidates: their AND
    possible = []
    for position, r in enumerate(readers):
        masks = []
        for active in r.active:
            mask = tables.free_rules[position]
            for t in active:
                mask |= tables.slot_rules[tables.term_offsets[position] + t]
            masks.append(mask)
        possible.append(masks)
    candidates, most = [], n_rules // WORTH_IT
    for index in np.ndindex(*shape):
        fired = -1
        for masks, u in zip(possible, index):
            fired &= masks[u]
        rules = _bits(fired)
        if len(rules) > most or cells * len(rules) * width > MAX_TABLE_ENTRIES:
            return None
        candidates.append(rules)
    return SparsePath(fis, tables, readers, candidates, outputs)
