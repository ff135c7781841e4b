"""The gridded (trapezoid-rule) centroid of a min-implication, max-aggregation output,
without building the aggregated set.

On the grid y_k with trapezoid weights w_k the aggregated set is
f_k = max_t min(α_t, μ_t(y_k)). By inclusion–exclusion
max_t g_t = Σ_S (−1)^(|S|+1) min(min_S α, m_S), where m_S(y_k) = min_{t∈S} μ_t(y_k)
is a fixed profile. For one profile and one level a,

    Σ_k w_k min(a, m_k) = Σ_{m_k ≤ a} w_k m_k + a Σ_{m_k > a} w_k,

which is one bisection into the sorted profile and two prefix sums (and the same
for the moment with w_k y_k). So a point costs a bisection per non-empty subset of
terms instead of a pass over the grid; the numbers are the grid's, to rounding.
Subsets whose profile is zero everywhere (terms that never overlap) are dropped.
"""

from __future__ import annotations

from bisect import bisect_right
from itertools import combinations
from typing import Sequence

import numpy as np

# Inclusion–exclusion over more overlapping subsets than this is not worth it.
MAX_SUBSETS = 64


class GridCentroid:
    def __init__(self, universe: np.ndarray, term_mu: np.ndarray):
        weights = np.ones(universe.size)
        weights[0] = weights[-1] = 0.5
        self.subsets: list[tuple[int, ...]] = []
        self.signs: list[float] = []
        self._sorted: list[list[float]] = []
        self._prefix: list[tuple[list[float], list[float], list[float], list[float]]] = []
        self._arrays: list[tuple[np.ndarray, ...]] = []
        for subset, profile in _overlapping_subsets(term_mu):
            order = np.argsort(profile, kind="stable")
            m, w, y = profile[order], weights[order], universe[order]
            prefix = [np.concatenate([[0.0], np.cumsum(v)]) for v in (w * m, w, w * y * m, w * y)]
            self.subsets.append(subset)
            self.signs.append(1.0 if len(subset) % 2 else -1.0)
            self._sorted.append(m.tolist())
            self._prefix.append(tuple(p.tolist() for p in prefix))  # type: ignore[arg-type]
            self._arrays.append((m,) + tuple(prefix))

    @property
    def usable(self) -> bool:
        return 0 < len(self.subsets) <= MAX_SUBSETS

    def scalar(self, alpha: Sequence[float]) -> float:
        area = moment = 0.0
        levels = [alpha[s[0]] if len(s) == 1 else (min(alpha[s[0]], alpha[s[1]]) if len(s) == 2 else min([alpha[t] for t in s]))
                  for s in self.subsets]
        for a, sign, m, (wm, w, wym, wy) in zip(levels, self.signs, self._sorted, self._prefix):
            if a <= 0.0:
                continue
            j = bisect_right(m, a)
            area += sign * (wm[j] + a * (w[-1] - w[j]))
            moment += sign * (wym[j] + a * (wy[-1] - wy[j]))
        return moment / area if area > 0.0 else float("nan")

    def batch(self, alpha: np.ndarray) -> np.ndarray:
        """``alpha`` (n_terms, B) → centroids (B,), NaN where the set is empty."""
        area = np.zeros(alpha.shape[1])
        moment = np.zeros(alpha.shape[1])
        for subset, sign, (m, wm, w, wym, wy) in zip(self.subsets, self.signs, self._arrays):
            a = alpha[subset[0]] if len(subset) == 1 else np.minimum.reduce(alpha[list(subset)])
            j = np.searchsorted(m, a, side="right")
            part_area = wm[j] + a * (w[-1] - w[j])
            part_moment = wym[j] + a * (wy[-1] - wy[j])
            live = a > 0.0  # as the scalar version: a subset at level 0 adds nothing
            area += np.where(live, sign * part_area, 0.0)
            moment += np.where(live, sign * part_moment, 0.0)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(area > 0.0, moment / area, np.nan)


def _overlapping_subsets(term_mu: np.ndarray):
    """(subset, profile) for every set of terms whose pointwise min is not all zero."""
    n = term_mu.shape[0]
    singles = {t for t in range(n) if term_mu[t].max() > 0.0}
    alive = {(t,): term_mu[t] for t in sorted(singles)}
    yield from alive.items()
    size = 1
    while alive and size < n:
        size += 1
        grown = {}
        for subset in combinations(range(n), size):
            head = alive.get(subset[:-1])
            if head is None or subset[-1] not in singles:
                continue
            profile = np.minimum(head, term_mu[subset[-1]])
            if profile.max() > 0.0:
                grown[subset] = profile
        yield from grown.items()
        alive = grown
        if len(grown) > MAX_SUBSETS:
            return
