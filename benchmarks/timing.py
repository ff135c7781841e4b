"""Wall-clock medians: what every number of ``fuzzy-diag bench`` is made of."""

from __future__ import annotations

import statistics
import time
from typing import Callable


def seconds_per_call(fn: Callable[[], object], *, repeats: int = 7, target_s: float = 0.05) -> float:
    """Median over ``repeats`` runs of the time of one call; each run loops long enough
    (about ``target_s``) for the clock's resolution not to matter."""
    fn()  # warm-up: caches, lazy imports
    number = 1
    while True:
        start = time.perf_counter()
        for _ in range(number):
            fn()
        elapsed = time.perf_counter() - start
        if elapsed >= target_s / 4 or number >= 1 << 20:
            break
        number *= 2
    number = max(1, int(number * target_s / max(elapsed, 1e-9)))
    runs = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        runs.append((time.perf_counter() - start) / number)
    return statistics.median(runs)


def seconds_once(fn: Callable[[], object], *, repeats: int = 5) -> float:
    """Median of ``repeats`` single calls (for calls that take long already)."""
    fn()
    runs = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - start)
    return statistics.median(runs)
