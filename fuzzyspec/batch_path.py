"""The vectorised fast path: many points at once, in cache-sized chunks.

Rule files with many more rules than can fire at a point go through the sparse path
(:mod:`fuzzyspec.sparse_path`, same bits); the dense one below computes every rule.

Memberships go into one flat (slots × chunk) matrix laid out by
:mod:`fuzzyspec.rule_tables`; the rule strengths are then one fancy index per clause
column of the padded index table and an in-place product (or min). Chunks keep the
working set in the processor's cache, which matters more than the number of numpy
calls once a chunk holds a few thousand points.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from .finite import NotFinite
from .membership_kernels import array_kernel, wrapped_array_kernel
from .norms import S_NORM_ARRAYS, T_NORM_ARRAYS, hedged_array
from .rule_tables import RuleTables
from .sparse_path import build_sparse_path

if TYPE_CHECKING:  # pragma: no cover
    from .inference import FuzzySystem

# Elements of the (rules × chunk) strength matrix per chunk: ~1 MB of float64, and at
# most 4096 points (measured best on the project machine: 2 MB of L2 per core).
_CHUNK_ELEMENTS = 1 << 17
_MIN_CHUNK, _MAX_CHUNK = 256, 4096
_UNBUILT = object()


class BatchPath:
    def __init__(self, fis: "FuzzySystem", tables: RuleTables):
        self.fis = fis
        self.tables = tables
        self.and_name = fis.spec.and_operator
        self.t_norm = T_NORM_ARRAYS[self.and_name]
        self.s_norm = S_NORM_ARRAYS[fis.spec.operators.or_]
        self.hedges = {hedges: hedged_array(hedges) for kind, hedges, _ in tables.derived if kind == "hedge"}
        self.weights = None if tables.unweighted else np.array(tables.weights)[:, None]
        self.columns = [tables.padded[:, j].copy() for j in range(tables.padded.shape[1])]
        self.kernels = []
        for i in fis._inputs:
            kernels = [array_kernel(t) for t in i.terms]
            if i.spec.circular is not None:
                kernels = [wrapped_array_kernel(k, i.spec.circular.period, c) for k, c in zip(kernels, i.copies)]
            self.kernels.append((i.name, kernels))
        self.outputs = [fis.output_plan(name) for name in fis.output_names]
        per_point = max(len(tables.rule_slots), tables.n_slots)
        if fis.type == "mamdani":
            # The exact centroid holds a few arrays of (pieces × chunk); the gridded shortcut
            # a few of (chunk,); a sampled set, (chunk × universe).
            per_point = max(per_point, 4 * max(_mamdani_width(p) for p in self.outputs))
        self.chunk = int(min(max(_CHUNK_ELEMENTS // per_point, _MIN_CHUNK), _MAX_CHUNK))
        self.sparse = _UNBUILT

    def __call__(self, x: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """``x``: inputs already read, clipped and wrapped, all of one shape."""
        if self.sparse is _UNBUILT:  # built on first use: scalar-only callers never pay for it
            self.sparse = build_sparse_path(self.fis, self.tables, self.outputs)
        if self.sparse is not None:
            return self.sparse(x)
        return self.dense(x)

    def dense(self, x: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Every rule at every point (the path for small rule bases, and the sparse path's yardstick)."""
        shape = next(iter(x.values())).shape
        flat = {k: np.ascontiguousarray(v, dtype=float).reshape(-1) for k, v in x.items()}
        n = next(iter(flat.values())).size
        out = {plan.name: np.empty(n) for plan in self.outputs}
        for start in range(0, n, self.chunk):
            part = {k: v[start:start + self.chunk] for k, v in flat.items()}
            size = next(iter(part.values())).size
            if size == 1:
                # numpy sums the rows of a (rules, 1) array pairwise (it is one contiguous run),
                # not one after another as it does for two columns or more: two copies of the
                # point keep the scalar path's order.
                part = {k: np.repeat(v, 2) for k, v in part.items()}
            strengths = self.strengths(part)
            for plan in self.outputs:
                try:
                    out[plan.name][start:start + size] = plan.batch(strengths, part)[:size]
                except NotFinite as exc:  # (a single point was doubled above: column 1 is column 0)
                    raise NotFinite(exc.what, None if exc.column is None else start + min(exc.column, size - 1)) from None
        return {k: v.reshape(shape) for k, v in out.items()}

    def memberships(self, part: Mapping[str, np.ndarray]) -> np.ndarray:
        t = self.tables
        n = next(iter(part.values())).size
        m = np.empty((t.n_slots, n))
        slot = 0
        for name, kernels in self.kernels:
            v = part[name]
            for kernel in kernels:
                kernel(v, m[slot])
                slot += 1
        m[t.one_slot] = 1.0
        for j, (kind, hedges, slots) in enumerate(t.derived):
            if kind == "hedge":
                m[t.first_derived + j] = self.hedges[hedges](m[slots[0]])  # type: ignore[misc]
                continue
            norm = self.t_norm if kind == "and" else self.s_norm
            degree = m[slots[0]]
            for s in slots[1:]:
                degree = norm(degree, m[s])
            m[t.first_derived + j] = degree
        return m

    def strengths(self, part: Mapping[str, np.ndarray]) -> np.ndarray:
        """(n_rules, chunk), weights applied."""
        m = self.memberships(part)
        s = m[self.columns[0]]
        for c in self.columns[1:]:
            if self.and_name == "min":
                np.minimum(s, m[c], out=s)
            elif self.and_name == "product":
                s *= m[c]
            else:
                s = self.t_norm(s, m[c])
        if self.weights is not None:
            s *= self.weights
        return s


def _mamdani_width(plan) -> int:
    if plan.exact is not None:
        return 4 * plan.exact.n_pieces  # ~512-point chunks for 15 pieces: best measured
    return 8 if plan.grid is not None else plan.universe.size
