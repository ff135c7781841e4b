"""Defuzzifiers for Mamdani outputs, on a sampled universe.

Each takes the universe ``y`` (shape ``(N,)``, evenly spaced) and aggregated
memberships ``mu`` (shape ``(..., N)``) and returns one crisp value per leading index.
Where the aggregated set is empty (all zero) the result is NaN; the caller applies the
file's "no rule fired" choice there. Integrals use the trapezoid rule, whose error on
a piecewise-linear set falls with the square of the grid step.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

# Memberships within this fraction of the maximum count as "at the maximum" (grid
# round-off). Relative: a set whose peak is 1e-15 has its own maximum, not every point.
_AT_MAXIMUM = 1e-12


def _trapezoid_weights(n: int) -> np.ndarray:
    weights = np.ones(n)
    weights[0] = weights[-1] = 0.5
    return weights


def centroid(y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    weights = _trapezoid_weights(y.size) * mu
    area = weights.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(area > 0, (weights * y).sum(axis=-1) / area, np.nan)


def bisector(y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    """The y that splits the area under the set in two equal halves."""
    step = y[1] - y[0]
    segments = 0.5 * (mu[..., 1:] + mu[..., :-1]) * step
    cumulative = np.concatenate([np.zeros(mu.shape[:-1] + (1,)), np.cumsum(segments, axis=-1)], axis=-1)
    total = cumulative[..., -1]
    half = 0.5 * total
    # First grid index where the running area reaches half, then interpolate inside.
    index = np.clip(np.argmax(cumulative >= half[..., None], axis=-1), 1, y.size - 1)
    before = np.take_along_axis(cumulative, (index - 1)[..., None], axis=-1)[..., 0]
    after = np.take_along_axis(cumulative, index[..., None], axis=-1)[..., 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        fraction = np.where(after > before, (half - before) / (after - before), 0.0)
    result = y[index - 1] + fraction * step
    return np.where(total > 0, result, np.nan)


def _maximum_mask(mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    peak = mu.max(axis=-1, keepdims=True)
    return (mu >= peak - _AT_MAXIMUM * peak) & (peak > 0), peak[..., 0] > 0


def mean_of_maximum(y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    mask, fired = _maximum_mask(mu)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(fired, (mask * y).sum(axis=-1) / mask.sum(axis=-1), np.nan)


def smallest_of_maximum(y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    mask, fired = _maximum_mask(mu)
    return np.where(fired, y[np.argmax(mask, axis=-1)], np.nan)


def largest_of_maximum(y: np.ndarray, mu: np.ndarray) -> np.ndarray:
    mask, fired = _maximum_mask(mu)
    last = y.size - 1 - np.argmax(mask[..., ::-1], axis=-1)
    return np.where(fired, y[last], np.nan)


DEFUZZIFIERS: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "centroid": centroid,
    "bisector": bisector,
    "mean_of_maximum": mean_of_maximum,
    "smallest_of_maximum": smallest_of_maximum,
    "largest_of_maximum": largest_of_maximum,
}
