"""The exact centroid of a Mamdani output whose terms are piecewise linear.

With max aggregation the aggregated set is f(y) = max_t g_t(y), where each term's
implied set is g_t = min(α_t, μ_t) (min implication) or α_t · μ_t (product), α_t the
strongest firing of the rules that conclude term t. Between consecutive corners of
all the terms (the *elementary intervals*, fixed at load time) every μ_t is a straight
line, so f is piecewise linear there too, with kinks only where a line meets a level
α_s or another line. Collecting those points, f is linear between neighbours and

    area = Σ h (f₀ + f₁) / 2,    moment = Σ h (f₀ (2y₀ + y₁) + f₁ (y₀ + 2y₁)) / 6

are exact; the centroid is moment / area.

For min implication no sorting is needed: by inclusion–exclusion
max_t g_t = Σ_S (−1)^(|S|+1) min_{t∈S} g_t over the non-empty sets S of terms active
on an interval, and min_{t∈S} g_t = min(min_S α, lower envelope of the S lines). The
envelope is fixed at load time as a few straight pieces, so every summand is one
line clipped at one level on a known sub-interval — two trapezoids, in closed form,
with one kink at (level − intercept) / slope. Product implication (levels scale the
lines, so their crossings move) collects the candidate kinks and sorts them.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from typing import Mapping, Sequence

import numpy as np

from .terms import Term

# A line whose values on an interval stay below this is treated as zero there.
_NEGLIGIBLE = 1e-12


@dataclass(frozen=True)
class _Piece:
    """One summand: ``sign`` × ∫ min(level of ``subset``, slope·y + intercept) over [lo, hi]."""

    lo: float
    hi: float
    slope: float
    intercept: float
    subset: tuple[int, ...]
    sign: float


@dataclass(frozen=True)
class _Interval:
    lo: float
    hi: float
    active: tuple[int, ...]                   # terms not identically zero here
    slopes: tuple[float, ...]                 # per active term: μ = slope·y + intercept
    intercepts: tuple[float, ...]
    crossings: tuple[float, ...]              # where two active lines meet, inside (lo, hi)


def elementary_intervals(terms: Sequence[Term], lo: float, hi: float) -> list[_Interval]:
    """Split [lo, hi] at every corner of every term; on each piece each μ_t is linear."""
    cuts = {lo, hi}
    for term in terms:
        cuts.update(x for x, _ in term.breakpoints() or () if lo < x < hi)
    points = sorted(cuts)
    intervals = []
    for p, q in zip(points, points[1:]):
        lines = [_line_on(term, p, q) for term in terms]
        active = tuple(t for t, (s, i) in enumerate(lines) if max(s * p + i, s * q + i) > _NEGLIGIBLE)
        slopes = tuple(lines[t][0] for t in active)
        intercepts = tuple(lines[t][1] for t in active)
        crossings = tuple(
            y for a in range(len(active)) for b in range(a + 1, len(active))
            if slopes[a] != slopes[b]
            for y in [(intercepts[b] - intercepts[a]) / (slopes[a] - slopes[b])] if p < y < q
        )
        intervals.append(_Interval(p, q, active, slopes, intercepts, crossings))
    return intervals


def inclusion_exclusion_pieces(intervals: list[_Interval]) -> list[_Piece]:
    """Every (sub-interval, line, subset of terms, sign) summand of the min-implication sum."""
    pieces = []
    for iv in intervals:
        lines = dict(zip(iv.active, zip(iv.slopes, iv.intercepts)))
        for size in range(1, len(iv.active) + 1):
            sign = 1.0 if size % 2 else -1.0
            for subset in combinations(iv.active, size):
                for lo, hi, (slope, intercept) in _lower_envelope([lines[t] for t in subset], iv.lo, iv.hi):
                    pieces.append(_Piece(lo, hi, slope, intercept, subset, sign))
    return pieces


def _lower_envelope(lines: list[tuple[float, float]], p: float, q: float) -> list[tuple[float, float, tuple[float, float]]]:
    """min over ``lines`` on [p, q] as (lo, hi, line) pieces."""
    cuts = {p, q}
    for (s0, i0), (s1, i1) in combinations(lines, 2):
        if s0 != s1:
            y = (i1 - i0) / (s0 - s1)
            if p < y < q:
                cuts.add(y)
    points = sorted(cuts)
    pieces: list[tuple[float, float, tuple[float, float]]] = []
    for lo, hi in zip(points, points[1:]):
        mid = 0.5 * (lo + hi)
        line = min(lines, key=lambda l: l[0] * mid + l[1])
        if pieces and pieces[-1][2] == line:
            pieces[-1] = (pieces[-1][0], hi, line)
        else:
            pieces.append((lo, hi, line))
    return pieces


def _line_on(term: Term, p: float, q: float) -> tuple[float, float]:
    """(slope, intercept) of μ on (p, q), read at two inner points (μ is linear there)."""
    u, v = p + 0.25 * (q - p), p + 0.75 * (q - p)
    fu, fv = term.mu(u), term.mu(v)
    slope = (fv - fu) / (v - u)
    return slope, fu - slope * u


class ExactCentroid:
    """Compiled for one output: call :meth:`scalar` or :meth:`batch` with term levels α."""

    def __init__(self, terms: Mapping[str, Term], lo: float, hi: float, implication: str):
        self.n_terms = len(terms)
        self.product = implication == "product"
        self.terms = list(terms.values())
        self.intervals = elementary_intervals(self.terms, lo, hi)
        # Where a set of zero area can still be non-zero: the terms' corners in the range.
        self.corners = sorted({x for term in self.terms for x, _ in term.breakpoints() or () if lo <= x <= hi})
        self.n_pieces = 8 * len(self.intervals)  # the sorted version's arrays per point, roughly
        if self.product:
            self._batch_tables()
        else:
            self._piece_tables(inclusion_exclusion_pieces(self.intervals))

    def scalar(self, alpha: Sequence[float]) -> float:
        """The centroid for term levels ``alpha``; NaN when the aggregated set is empty."""
        value = self._sorted_scalar(alpha) if self.product else self._pieces_scalar(alpha)
        return self.zero_area(alpha) if value != value else value

    def batch(self, alpha: np.ndarray) -> np.ndarray:
        """Centroids for ``alpha`` of shape (n_terms, B); NaN where the set is empty."""
        if self.product:
            values = self._sorted_batch(alpha)
        elif self._subsets:
            values = self._pieces_batch(alpha)
        else:
            values = np.full(alpha.shape[1], np.nan)
        for b in np.nonzero(np.isnan(values) & (alpha.max(axis=0) > 0.0))[0]:
            values[b] = self.zero_area(alpha[:, b].tolist())
        return values

    def zero_area(self, alpha: Sequence[float]) -> float:
        """The centroid of a set that fired but has zero area (only zero-width terms, such as
        triangle(a=0, b=0, c=0)): its spikes' positions weighted by their heights — what the
        gridded centroid gives when the spikes lie on grid points. NaN if nothing is left."""
        weight = moment = 0.0
        for x in self.corners:
            degrees = [term.mu(x) for term in self.terms]
            f = max((a * m if self.product else min(a, m)) for a, m in zip(alpha, degrees))
            weight += f
            moment += f * x
        return moment / weight if weight > 0.0 else float("nan")

    # -- min implication: inclusion–exclusion over clipped lines -------------------------
    def _piece_tables(self, pieces: list[_Piece]) -> None:
        subsets = list(dict.fromkeys(p.subset for p in pieces))
        self._subsets = subsets
        where = {subset: n for n, subset in enumerate(subsets)}
        self._scalar_pieces = [
            (where[p.subset], p.sign, p.lo, p.hi, p.slope, p.intercept, p.slope * p.lo + p.intercept, p.slope * p.hi + p.intercept)
            for p in pieces
        ]
        column = lambda values: np.array(values, dtype=float)[:, None]  # noqa: E731
        self.n_pieces = len(pieces)
        self._piece_subset = np.array([where[p.subset] for p in pieces], dtype=np.intp)
        self._piece_sign = np.array([p.sign for p in pieces])
        self._piece_lo, self._piece_hi = column([p.lo for p in pieces]), column([p.hi for p in pieces])
        self._piece_slope, self._piece_intercept = column([p.slope for p in pieces]), column([p.intercept for p in pieces])
        self._piece_inverse = column([1.0 / p.slope if p.slope != 0.0 else 0.0 for p in pieces])
        self._piece_at_lo = self._piece_slope * self._piece_lo + self._piece_intercept
        self._piece_at_hi = self._piece_slope * self._piece_hi + self._piece_intercept
        self._piece_lo2, self._piece_hi2 = 2.0 * self._piece_lo, 2.0 * self._piece_hi

    def _pieces_scalar(self, alpha: Sequence[float]) -> float:
        levels = [alpha[s[0]] if len(s) == 1 else min([alpha[t] for t in s]) for s in self._subsets]
        area = moment = 0.0
        for subset, sign, lo, hi, slope, intercept, at_lo, at_hi in self._scalar_pieces:
            a = levels[subset]
            if a <= 0.0:
                continue
            y = (a - intercept) / slope if slope != 0.0 else lo
            y = lo if y < lo else (hi if y > hi else y)
            fy = slope * y + intercept
            fy = a if fy > a else fy
            f0 = a if at_lo > a else at_lo
            f1 = a if at_hi > a else at_hi
            h0, h1 = y - lo, hi - y
            area += sign * (h0 * (f0 + fy) + h1 * (fy + f1))
            moment += sign * (h0 * (f0 * (2.0 * lo + y) + fy * (lo + 2.0 * y)) + h1 * (fy * (2.0 * y + hi) + f1 * (y + 2.0 * hi)))
        return (moment / 6.0) / (area / 2.0) if area > 0.0 else float("nan")

    def _pieces_batch(self, alpha: np.ndarray) -> np.ndarray:
        levels = np.stack([alpha[s[0]] if len(s) == 1 else np.minimum.reduce(alpha[list(s)]) for s in self._subsets])
        a = levels[self._piece_subset]                       # (pieces, B)
        lo, hi = self._piece_lo, self._piece_hi
        y = a - self._piece_intercept
        y *= self._piece_inverse
        np.maximum(y, lo, out=y)
        np.minimum(y, hi, out=y)
        fy = y * self._piece_slope
        fy += self._piece_intercept
        np.minimum(fy, a, out=fy)
        f0 = np.minimum(a, self._piece_at_lo)
        f1 = np.minimum(a, self._piece_at_hi, out=a)
        h0, h1 = y - lo, hi - y
        # The two trapezoids (lo, f0)–(y, fy)–(hi, f1), as four products and their weights.
        t0, t1 = h0 * f0, h0 * fy
        t2, t3 = h1 * fy, h1 * f1
        area = t0 + t1
        area += t2
        area += t3
        y2 = y + y
        moment = t0 * (y + self._piece_lo2)
        moment += t1 * (y2 + lo)
        moment += t2 * (y2 + hi)
        moment += t3 * (y + self._piece_hi2)
        # einsum, not a matrix product: BLAS would start threads for this tiny product,
        # which on a shared 2-core machine costs more than the sum itself.
        area = np.einsum("p,pb->b", self._piece_sign, area)
        moment = np.einsum("p,pb->b", self._piece_sign, moment)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(area > 0.0, (moment / 6.0) / (area / 2.0), np.nan)

    # -- product implication: sorted candidate kinks --------------------------------------
    def _sorted_scalar(self, alpha: Sequence[float]) -> float:
        area = moment = 0.0
        for iv in self.intervals:
            live = [(alpha[t], s, i) for t, s, i in zip(iv.active, iv.slopes, iv.intercepts) if alpha[t] > 0.0]
            if not live:
                continue
            ys = self._kinks(iv, live)
            fs = self._values(live, ys)
            for y0, y1, f0, f1 in zip(ys, ys[1:], fs, fs[1:]):
                h = y1 - y0
                area += h * (f0 + f1)
                moment += h * (f0 * (2.0 * y0 + y1) + f1 * (y0 + 2.0 * y1))
        return (moment / 6.0) / (area / 2.0) if area > 0.0 else float("nan")

    def _values(self, live: list[tuple[float, float, float]], ys: list[float]) -> list[float]:
        fs = []
        for y in ys:
            best = 0.0
            for a, s, i in live:
                v = s * y + i
                v = a * v if self.product else (a if v > a else v)
                if v > best:
                    best = v
            fs.append(best)
        return fs

    def _kinks(self, iv: _Interval, live: list[tuple[float, float, float]]) -> list[float]:
        p, q = iv.lo, iv.hi
        ys = [p, q]
        if self.product:
            for n, (a0, s0, i0) in enumerate(live):
                for a1, s1, i1 in live[n + 1:]:
                    d = a0 * s0 - a1 * s1
                    if d != 0.0:
                        y = (a1 * i1 - a0 * i0) / d
                        if p < y < q:
                            ys.append(y)
        else:
            ys.extend(iv.crossings)
            for _, s, i in live:
                if s != 0.0:
                    for a, _, _ in live:
                        y = (a - i) / s
                        if p < y < q:
                            ys.append(y)
        ys.sort()
        return ys

    def _batch_tables(self) -> None:
        """Active terms padded to the same count per interval with a zero 'term'."""
        k = max([len(iv.active) for iv in self.intervals] + [1])
        n = len(self.intervals)
        self._k = k
        self._index = np.full((n, k), self.n_terms, dtype=np.intp)   # column n_terms of α is 0
        self._slope = np.zeros((n, k))
        self._intercept = np.zeros((n, k))
        self._lo = np.array([iv.lo for iv in self.intervals])[:, None]
        self._hi = np.array([iv.hi for iv in self.intervals])[:, None]
        pairs = k * (k - 1) // 2
        self._crossings = np.repeat(self._lo, max(pairs, 1), axis=1)
        for j, iv in enumerate(self.intervals):
            m = len(iv.active)
            self._index[j, :m] = iv.active
            self._slope[j, :m] = iv.slopes
            self._intercept[j, :m] = iv.intercepts
            self._crossings[j, :len(iv.crossings)] = iv.crossings
        with np.errstate(divide="ignore"):
            self._inverse_slope = np.where(self._slope != 0.0, 1.0 / np.where(self._slope != 0.0, self._slope, 1.0), 0.0)

    def _sorted_batch(self, alpha: np.ndarray) -> np.ndarray:
        levels = np.concatenate([alpha.T, np.zeros((alpha.shape[1], 1))], axis=1)[:, self._index]  # (B, J, k)
        ys = self._batch_kinks(levels)
        ys.sort(axis=-1)
        fs = self._batch_values(levels, ys)
        h = np.diff(ys, axis=-1)
        y0, y1, f0, f1 = ys[..., :-1], ys[..., 1:], fs[..., :-1], fs[..., 1:]
        area = (h * (f0 + f1)).sum(axis=(1, 2)) / 2.0
        moment = (h * (f0 * (2.0 * y0 + y1) + f1 * (y0 + 2.0 * y1))).sum(axis=(1, 2)) / 6.0
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(area > 0.0, moment / area, np.nan)

    def _batch_kinks(self, levels: np.ndarray) -> np.ndarray:
        b, j, k = levels.shape
        ends = [np.broadcast_to(self._lo, (b, j, 1)), np.broadcast_to(self._hi, (b, j, 1))]
        if self.product:
            scaled_s = levels * self._slope
            scaled_i = levels * self._intercept
            a, c = np.triu_indices(k, 1)
            with np.errstate(invalid="ignore", divide="ignore"):
                meet = (scaled_i[..., c] - scaled_i[..., a]) / (scaled_s[..., a] - scaled_s[..., c])
            meet = np.where(np.isfinite(meet), meet, self._lo)
            candidates = np.concatenate(ends + [meet], axis=-1)
        else:
            # Line s meets level t: y = (α_t − intercept_s) / slope_s, for every pair (s, t).
            meet = (levels[:, :, None, :] - self._intercept[None, :, :, None]) * self._inverse_slope[None, :, :, None]
            fixed = np.broadcast_to(self._crossings, (b,) + self._crossings.shape)
            candidates = np.concatenate(ends + [meet.reshape(b, j, k * k), fixed], axis=-1)
        return np.clip(candidates, self._lo, self._hi)

    def _batch_values(self, levels: np.ndarray, ys: np.ndarray) -> np.ndarray:
        fs = np.zeros(ys.shape)
        for t in range(self._k):
            line = ys * self._slope[:, t, None] + self._intercept[:, t, None]
            level = levels[:, :, t, None]
            np.maximum(fs, line * level if self.product else np.minimum(line, level), out=fs)
        return fs
