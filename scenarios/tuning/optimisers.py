"""The optimisers: CMA-ES (the ``cma`` package, the default) and scipy's differential evolution.

Both work on the unit cube (every parameter scaled to [0, 1] by its bounds) and see the
objective only through ``evaluate(population) -> values``, called once per generation
with the whole population, so the caller can run a generation in parallel, checkpoint
after it and count it. Both are deterministic for a seed: CMA-ES draws its samples from
its own ``numpy.random.Generator`` (``randn`` option), differential evolution from
``rng``. That is what makes a resumed tune end where an uninterrupted one ends: the
caller replays the optimiser from the start, answering the generations already run from
its checkpoint (scenarios/tuning/checkpoint.py) instead of simulating them again.
"""

from __future__ import annotations

import inspect
import warnings
from typing import Callable, Sequence

import numpy as np

from .tune_file import OptimiserSpec

Evaluate = Callable[[Sequence[np.ndarray]], list[float]]


class MissingOptimiser(Exception):
    """The optimiser's package is not installed (the message says which extra to install)."""


def minimise(evaluate: Evaluate, start: np.ndarray, spec: OptimiserSpec) -> None:
    """Run ``spec.generations`` generations of ``spec.method`` from ``start`` (in the unit cube)."""
    if spec.method == "cma_es":
        _cma_es(evaluate, start, spec)
    else:
        _differential_evolution(evaluate, start, spec)


def _cma_es(evaluate: Evaluate, start: np.ndarray, spec: OptimiserSpec) -> None:
    try:
        import cma
    except ImportError:
        raise MissingOptimiser("CMA-ES needs the cma package: pip install 'fuzzy-diag[tune]'") from None
    rng = np.random.default_rng(spec.seed)
    options = {"bounds": [0.0, 1.0], "popsize": spec.population, "seed": spec.seed + 1, "verbose": -9,
               "verb_log": 0, "verb_disp": 0, "maxiter": spec.generations,
               "randn": lambda *shape: rng.standard_normal(shape),
               "tolfun": 0.0, "tolx": 0.0, "tolfunhist": 0.0, "tolstagnation": 10 ** 9, "tolflatfitness": 10 ** 9}
    n = len(start)
    # cma does not support one dimension (its step-size limits fail on it): a second,
    # unused coordinate makes the problem 2-D; the objective never sees it.
    x0 = np.clip(start, 0.0, 1.0).tolist() + ([0.5] if n == 1 else [])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # cma warns about its own clipping and small populations
        es = cma.CMAEvolutionStrategy(x0, spec.sigma, options)
        for _ in range(spec.generations):
            population = es.ask()
            values = evaluate([np.asarray(u[:n], float) for u in population])
            es.tell(population, values)


def _differential_evolution(evaluate: Evaluate, start: np.ndarray, spec: OptimiserSpec) -> None:
    try:
        from scipy.optimize import differential_evolution
        from scipy.stats import qmc
    except ImportError:
        raise MissingOptimiser("differential evolution needs scipy: pip install 'fuzzy-diag[tune]'") from None
    n = len(start)
    size = max(spec.population, 5)        # scipy needs at least five members
    init = qmc.LatinHypercube(d=n, seed=np.random.default_rng(spec.seed)).random(size)
    init[0] = np.clip(start, 0.0, 1.0)    # the hand-tuned start is a member from the first generation

    def objective(x: np.ndarray) -> np.ndarray:   # vectorized: x is (n, population)
        return np.asarray(evaluate([np.asarray(column, float) for column in np.atleast_2d(x.T)]))

    keywords = {"rng" if "rng" in inspect.signature(differential_evolution).parameters else "seed":
                np.random.default_rng(spec.seed + 1)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        differential_evolution(objective, [(0.0, 1.0)] * n, init=init, maxiter=spec.generations - 1, tol=0.0,
                               atol=0.0, polish=False, updating="deferred", vectorized=True, **keywords)
