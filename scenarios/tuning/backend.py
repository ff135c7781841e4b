"""How a tune runs its candidates: (controller overrides, world) pairs in, metrics out.

The tuner only ever calls :meth:`Backend.run` with a list of tasks, each a world and the
``--set`` items of one candidate controller, and gets one metrics dict per task (the
runner's metrics.json without provenance) or ``{"error": message}`` for a candidate that
does not load. A generation is one call (candidates × worlds), so an engine that runs
many worlds at once serves a whole generation.

:class:`BatchBackend` (what ``fuzzy-diag tune`` uses) runs them through scenarios/batch.py:
each candidate's worlds stepped together by the lockstep simulator, in worker processes
(``--jobs``) or on a Dask cluster (``--scheduler``). :class:`ProcessBackend` runs one
world at a time through the plain runner in worker processes that compile each candidate
once (scenarios/prepare.py's cache): the reference the batched path is checked against.
Neither ever compiles a rule file per world.
"""

from __future__ import annotations

import dataclasses
import signal
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Callable, Protocol, Sequence

from fuzzyspec.errors import EvaluationError, SpecError

from ..world import World

Task = tuple[World, tuple[str, ...]]
DROPPED = ("provenance", "reference", "final_pose", "time_in_mode_s", "contact", "in_the_way_at_end")


class Backend(Protocol):
    def run(self, tasks: Sequence[Task], on_done: Callable[[], None] | None = None) -> list[dict]: ...

    def close(self) -> None: ...


def run_task(task: Task) -> dict:
    """One world under one candidate; a candidate that does not load (or whose inference
    meets a non-finite number) gives ``{"error": ...}`` rather than stopping the tune."""
    from ..batch import hierarchy_of
    from ..runner import run

    world, items = task
    try:
        result = run(world, hierarchy=hierarchy_of(world, items))
    except (SpecError, EvaluationError) as exc:
        return {"error": str(exc)}
    return _kept(result.metrics)


@dataclasses.dataclass
class ProcessBackend:
    """Tasks in ``jobs`` worker processes (one pool for the whole tune), or in this process."""

    jobs: int = 1
    _pool: ProcessPoolExecutor | None = None

    def run(self, tasks: Sequence[Task], on_done: Callable[[], None] | None = None) -> list[dict]:
        if self.jobs <= 1 or len(tasks) <= 1:
            out = []
            for task in tasks:
                out.append(run_task(task))
                if on_done:
                    on_done()
            return out
        if self._pool is None:
            self._pool = ProcessPoolExecutor(max_workers=self.jobs, initializer=_ignore_interrupts)
        futures = {self._pool.submit(run_task, task): i for i, task in enumerate(tasks)}
        results: dict[int, dict] = {}
        try:
            for future in as_completed(futures):
                results[futures[future]] = future.result()
                if on_done:
                    on_done()
        except BaseException:
            for future in futures:
                future.cancel()
            raise
        return [results[i] for i in range(len(tasks))]

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


@dataclasses.dataclass
class BatchBackend:
    """Tasks through scenarios/batch.py: lockstep batches (a candidate's worlds stepped
    together), in chunks, here, in ``jobs`` worker processes or on the Dask ``scheduler``.
    Each candidate is compiled once, here (scenarios/prepare.py's cache), and sent to the
    workers with its chunk; one that does not compile gives ``{"error": ...}`` without running."""

    jobs: int = 1
    scheduler: str | None = None

    def run(self, tasks: Sequence[Task], on_done: Callable[[], None] | None = None) -> list[dict]:
        from ..prepare import controller_for

        out: list[dict | None] = [None] * len(tasks)
        compiled: dict[tuple, object] = {}
        runnable: list[int] = []
        for k, (world, items) in enumerate(tasks):
            key = (str(world.hierarchy_path), world.rule_files, tuple(items))
            if key not in compiled:
                try:
                    compiled[key] = controller_for(world, items)
                except SpecError as exc:
                    compiled[key] = exc
            if isinstance(compiled[key], SpecError):
                out[k] = {"error": str(compiled[key])}
                if on_done:
                    on_done()
            else:
                runnable.append(k)
        controllers = [compiled[(str(tasks[k][0].hierarchy_path), tasks[k][0].rule_files, tuple(tasks[k][1]))]
                       for k in runnable]
        for k, metrics in zip(runnable, self._metrics([tasks[k][0] for k in runnable], controllers, on_done)):
            out[k] = metrics
        return out  # type: ignore[return-value]

    def _metrics(self, worlds: list[World], controllers: list, on_done: Callable[[], None] | None) -> list[dict]:
        from ..batch import run_worlds

        def chunk_done(n: int) -> None:
            for _ in range(n if on_done else 0):
                on_done()  # type: ignore[misc]
        try:
            results = run_worlds(worlds, controllers=controllers, jobs=self.jobs, scheduler=self.scheduler,
                                 on_chunk=chunk_done)
            return [_kept(r.metrics) for r in results]
        except EvaluationError:
            return self._one_controller_at_a_time(worlds, controllers)

    def _one_controller_at_a_time(self, worlds: list[World], controllers: list) -> list[dict]:
        """After a non-finite number somewhere: each candidate alone, so only the one that met it fails."""
        from ..batch import run_worlds

        out: list[dict] = [{}] * len(worlds)
        for h in {id(c): c for c in controllers}.values():
            members = [k for k, c in enumerate(controllers) if c is h]
            try:
                results = run_worlds([worlds[k] for k in members], controllers=h, jobs=self.jobs, scheduler=self.scheduler)
                for k, r in zip(members, results):
                    out[k] = _kept(r.metrics)
            except EvaluationError as exc:
                for k in members:
                    out[k] = {"error": str(exc)}
        return out

    def close(self) -> None:
        pass


def _kept(metrics: dict) -> dict:
    return {k: v for k, v in metrics.items() if k not in DROPPED}


def _ignore_interrupts() -> None:
    """Ctrl-C is the parent's to handle (it keeps the checkpoint); workers finish their run."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def with_controller(world: World, hierarchy: Path) -> World:
    """``world`` run by ``hierarchy`` (the tune's), whatever controller its file names."""
    return dataclasses.replace(world, hierarchy_path=Path(hierarchy), rule_files=())


def run_controller(backend: Backend, hierarchy: Path, items: tuple[str, ...], worlds: Sequence[World]) -> list[dict]:
    """(hierarchy + ``--set`` items, worlds) → one metrics dict per world: the call in its plainest form."""
    return backend.run([(with_controller(w, hierarchy), tuple(items)) for w in worlds])
