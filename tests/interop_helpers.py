"""Random points for comparing two evaluations of one rule file."""

from __future__ import annotations

import numpy as np

import fuzzyspec


def random_points(fis: fuzzyspec.FuzzySystem, n: int, seed: int = 0, *, margin: float = 0.0) -> dict[str, np.ndarray]:
    """Inputs uniform over their ranges (circular ones over [min, max)); signals in ±200.

    ``margin`` > 0 also draws values that far beyond each end of a non-circular range
    (as a fraction of its width), to exercise clipping.
    """
    rng = np.random.default_rng(seed)
    points = {}
    for name in fis.input_names:
        spec = fis.input_spec(name)
        lo, hi = spec.range.min, spec.range.max
        if spec.circular is None:
            width = hi - lo
            lo, hi = lo - margin * width, hi + margin * width
            points[name] = rng.uniform(lo, hi, n)
        else:
            points[name] = np.minimum(rng.uniform(lo, hi, n), np.nextafter(hi, lo))
    for name in fis.signal_names:
        points[name] = rng.uniform(-200.0, 200.0, n)
    return points


def evaluate_each(fis: fuzzyspec.FuzzySystem, points: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Point by point (the scalar path), so that 'hold' sees the points in order."""
    n = len(next(iter(points.values())))
    rows = [fis.evaluate({k: float(v[i]) for k, v in points.items()}) for i in range(n)]
    return {o: np.array([r[o] for r in rows]) for o in fis.output_names}
