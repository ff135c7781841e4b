"""``fuzzy-diag tune``: closed-loop tuning of a hierarchy on generated worlds.

Read the tune file and every file it names (all checked before anything runs); evaluate
the start as generation 0; let the optimiser ask for generations, each one a single call
to the backend (candidates × training worlds); checkpoint after each; then round the best
candidate, write it as copies of the rule files, load them back, and run the written
files and the start on the training and the held-out suites for the report.
"""

from __future__ import annotations

import hashlib
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from fuzzyspec import builtins
from fuzzyspec.errors import Location, SpecError
from fuzzyspec.output_files import OutputFolder
from fuzzyspec.source import Document, read_document

from ..hierarchy import ROLES, Hierarchy, load_hierarchy
from ..runner import check_protection_margin
from . import optimisers
from .backend import Backend, Task, with_controller
from .checkpoint import Checkpoint, key_of
from .objective import Record, failed_score, score
from .parameters import LoadedFiles, ParameterSpace, build_space
from .rewrite import Change, replace_reference, rewrite, value_text
from .suites import SuiteWorld, load_suite, overlap
from .tune_file import TuneFile, named_file, read_tune_file

RULES_FOLDER = "rules"


@dataclass
class Setup:
    """A closed-loop tune ready to run: the tune file, the start, the space, the suites."""

    path: Path
    tune: TuneFile
    doc: Document
    hierarchy_path: Path
    hierarchy: Hierarchy
    files: LoadedFiles
    space: ParameterSpace
    train: list[SuiteWorld]
    validation: list[SuiteWorld]
    inputs: dict[str, str] = field(default_factory=dict)   # every file read → sha256

    @property
    def identity(self) -> dict:
        return {"tune": self.inputs[str(self.path.resolve())], "inputs": self.inputs}


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def resolve_tune_path(reference: str) -> Path:
    """A tune file: a path, or ``builtin:NAME`` among the shipped ones (rulebases/tune/)."""
    if not builtins.is_builtin(reference):
        return Path(reference)
    from fuzzy_diag import rulebases

    folder = rulebases.tune_directory()
    name = builtins.check_name(reference.removeprefix(builtins.PREFIX))
    path = folder / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in folder.glob("*.yaml"))
        raise SpecError.at(Location(reference), f"no built-in tune file '{name}'; built-in tune files: {', '.join(known)}")
    return path


def prepare(path: Path) -> Setup:
    tune, doc = read_tune_file(path)
    if tune.supervised:
        raise SpecError.at(Location(str(path)), "a supervised tune (rule_file, data) runs through supervised.prepare")
    base = path.parent
    hierarchy_path = named_file(doc, "hierarchy", base, "hierarchy file")
    hierarchy = load_hierarchy(hierarchy_path)
    files = LoadedFiles({role: read_document(hierarchy.files[role].path) for role in ROLES},
                        read_document(hierarchy_path))
    space = build_space(tune, doc, files)
    load_hierarchy(hierarchy_path, overrides=space.items(space.start))   # the items themselves load
    train = load_suite(tune.train, "train", doc, base, hierarchy_path)   # type: ignore[arg-type]
    validation = load_suite(tune.validation, "validation", doc, base, hierarchy_path)   # type: ignore[arg-type]
    repeated = overlap(train, validation)
    if repeated:
        raise SpecError([doc.problem(("validation",), f"the held-out suite repeats training worlds "
                                                      f"({', '.join(repeated[:3])}{' ...' if len(repeated) > 3 else ''})")])
    for w in train + validation:
        check_protection_margin(w.world, hierarchy)
    inputs = {str(path.resolve()): sha256(path), str(hierarchy_path.resolve()): sha256(hierarchy_path)}
    inputs.update({str(hierarchy.files[role].path): hierarchy.files[role].sha256 for role in ROLES})
    inputs.update({w.world.source: w.world.source_sha256 for w in train + validation})
    return Setup(path, tune, doc, hierarchy_path, hierarchy, files, space, train, validation, inputs)


# -- output names ------------------------------------------------------------------------------
def rule_copies(setup: Setup) -> dict[str, str]:
    """role (and "hierarchy") → the copy's name below DIR/rules/ (unique names)."""
    names: dict[str, str] = {"hierarchy": setup.hierarchy_path.name}
    for role in ROLES:
        name, n = Path(setup.hierarchy.files[role].path).name, 1
        while name in names.values():
            n += 1
            name = f"{Path(setup.hierarchy.files[role].path).stem}-{n}.yaml"
        names[role] = name
    return names


def output_names(setup: Setup) -> list[str]:
    from .report import REPORT_FILES

    return [f"{RULES_FOLDER}/{name}" for name in rule_copies(setup).values()] + list(REPORT_FILES)


# -- the run -----------------------------------------------------------------------------------
@dataclass
class Generation:
    index: int                # 0: the start
    of: int
    best: float               # best objective so far (the optimiser's view, penalties included)
    median: float             # this generation's median
    evaluated: int            # candidates simulated (not answered from the checkpoint)
    elapsed_s: float
    left_s: float | None


Hook = Callable[[Generation], None]


class Tuner:
    def __init__(self, setup: Setup, backend: Backend, root: Path, *, force: bool = False,
                 on_generation: Hook | None = None, on_run: Callable[[], None] | None = None):
        self.setup, self.backend = setup, backend
        self.space = setup.space
        self.spec = setup.tune.objective
        self.checkpoint = Checkpoint.load_or_new(root, setup.identity, force=force)
        self.own = OutputFolder(root, force=True)     # the checkpoint is this tune's own file
        self.on_generation, self.on_run = on_generation, on_run
        self.generation = 0
        self.best = math.inf
        self.begun = time.perf_counter()
        self.simulated_s = 0.0
        self.simulated_candidates = 0

    @property
    def total_generations(self) -> int:
        return self.setup.tune.optimiser.generations  # type: ignore[union-attr]

    def elapsed(self) -> float:
        return self.checkpoint.elapsed_s + time.perf_counter() - self.begun

    def run(self) -> np.ndarray:
        """Generation 0 (the start), then the optimiser's generations; the best values found."""
        self.evaluate_values([self.space.start])
        optimisers.minimise(lambda units: self.evaluate_values([self.space.from_unit(u) for u in units]),
                            self.space.to_unit(self.space.start), self.setup.tune.optimiser)  # type: ignore[arg-type]
        best = self.checkpoint.best_values()
        return self.space.start if best is None else best

    def evaluate_values(self, population: Sequence[np.ndarray]) -> list[float]:
        """One generation: repair, look up or simulate, score; what the optimiser should see."""
        begun = time.perf_counter()
        repaired = [self.space.repair(x) for x in population]
        fresh: dict[str, np.ndarray] = {}
        for (y, ordered) in repaired:
            k = key_of(y)
            if ordered and k not in self.checkpoint.evaluations and k not in fresh:
                fresh[k] = y
        self._simulate(fresh)
        values = []
        weight = self.setup.tune.constraints.repair_penalty
        for x, (y, ordered) in zip(population, repaired):
            base = self.checkpoint.evaluations[key_of(y)]["objective"] if ordered else \
                failed_score(len(self.setup.train), self.spec).objective  # type: ignore[arg-type]
            values.append(base + weight * self.space.penalty(x, y))
        self._close_generation(values, len(fresh), time.perf_counter() - begun)
        return values

    def _simulate(self, candidates: dict[str, np.ndarray]) -> None:
        if not candidates:
            return
        worlds = [w.world for w in self.setup.train]
        tasks: list[Task] = [(world, self.space.items(y)) for y in candidates.values() for world in worlds]
        metrics = self.backend.run(tasks, self.on_run)
        for c, (k, y) in enumerate(candidates.items()):
            runs = metrics[c * len(worlds):(c + 1) * len(worlds)]
            self.checkpoint.evaluations[k] = self._entry(y, runs, worlds)

    def _entry(self, y: np.ndarray, runs: list[dict], worlds) -> dict:
        errors = [m["error"] for m in runs if "error" in m]
        if errors:
            return {"x": y.tolist(), "error": errors[0], **failed_score(len(worlds), self.spec).as_dict()}  # type: ignore[arg-type]
        records = [Record.of(m, w) for m, w in zip(runs, worlds)]
        return {"x": y.tolist(), **score(records, self.spec).as_dict(), "records": [r.as_dict() for r in records]}  # type: ignore[arg-type]

    def _close_generation(self, values: list[float], evaluated: int, seconds: float) -> None:
        self.best = min(self.best, min(values))
        if evaluated:
            self.simulated_s += seconds
            self.simulated_candidates += evaluated
        # what is left: the remaining generations' candidates at this session's pace (some
        # may be repeats answered from the checkpoint, so it is an upper estimate)
        left = (self.total_generations - self.generation) * max(self.setup.tune.optimiser.population, len(values))  # type: ignore[union-attr]
        pace = self.simulated_s / self.simulated_candidates if self.simulated_candidates else None
        info = Generation(self.generation, self.total_generations, self.best, float(np.median(values)), evaluated,
                          self.elapsed(), None if pace is None else pace * left)
        if self.generation >= len(self.checkpoint.generations):
            self.checkpoint.generations.append({"generation": info.index, "best": info.best, "median": info.median,
                                                "population": len(values), "evaluated": evaluated,
                                                "elapsed_s": info.elapsed_s})
        if evaluated:
            self.save()
        self.generation += 1
        if self.on_generation:
            self.on_generation(info)

    def save(self) -> None:
        self.checkpoint.elapsed_s, self.begun = self.elapsed(), time.perf_counter()
        self.checkpoint.save(self.own)

    # -- the closing evaluations -----------------------------------------------------------------
    def closing(self, name: str, suite: list[SuiteWorld], hierarchy: Path | None) -> list[Record]:
        """The records of ``suite`` run by ``hierarchy`` (None: the start), kept in the checkpoint."""
        if name not in self.checkpoint.final:
            worlds = [w.world if hierarchy is None else with_controller(w.world, hierarchy) for w in suite]
            runs = self.backend.run([(w, ()) for w in worlds], self.on_run)
            errors = [m["error"] for m in runs if "error" in m]
            if errors:
                raise SpecError.at(Location(str(hierarchy)), errors[0])
            self.checkpoint.final[name] = {"records": [Record.of(m, w).as_dict() for m, w in zip(runs, worlds)]}
            self.save()
        return [Record(**r) for r in self.checkpoint.final[name]["records"]]


# -- the tuned files ---------------------------------------------------------------------------
def rounded(space: ParameterSpace, x: np.ndarray) -> list[str]:
    """The values as they will be written (rounded to 1/10,000 of each range), still ordered."""
    texts = [value_text(float(v), p.low, p.high) for p, v in zip(space.parameters, x)]
    if space.violations(np.array([float(t) for t in texts])):
        texts = [repr(float(v)) for v in x]   # rounding broke an ordering: write them in full
    return texts


def tuned_texts(setup: Setup, x: np.ndarray) -> tuple[dict[str, str], dict[str, list[Change]]]:
    """Copy name → text of every file of the tuned hierarchy, and the changes in each role."""
    names = rule_copies(setup)
    texts = rounded(setup.space, x)
    changes: dict[str | None, list[Change]] = {}
    for p, text in zip(setup.space.parameters, texts):
        if float(text) != p.start:
            changes.setdefault(p.role, []).append(Change(p.path, p.start, float(text), text))
    out: dict[str, str] = {}
    for role in ROLES:
        source = Path(setup.hierarchy.files[role].path)
        original = source.read_text(encoding="utf-8")
        out[names[role]] = rewrite(original, changes.get(role, []), setup.tune.name, str(source)) \
            if changes.get(role) else original
    hierarchy_text = setup.hierarchy_path.read_text(encoding="utf-8")
    if changes.get(None):
        hierarchy_text = rewrite(hierarchy_text, changes[None], setup.tune.name, str(setup.hierarchy_path))
    for role in ROLES:
        hierarchy_text = replace_reference(hierarchy_text, ("rulebases", role), names[role])
    out[names["hierarchy"]] = hierarchy_text
    return out, {str(role): c for role, c in changes.items()}
