"""One closed-loop tune from start to report: what ``fuzzy-diag tune`` calls.

The order matters for honesty: the figures in the report are those of the files written
(the best candidate rounded for readability, loaded back from DIR), not of the
optimiser's unrounded best, and the held-out suite is run only after the search.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from fuzzyspec.output_files import OutputError, OutputFolder

from ..hierarchy import load_hierarchy
from .backend import Backend
from .checkpoint import key_of
from .objective import Record, score
from .report import write_report
from .tuner import RULES_FOLDER, Hook, Setup, Tuner, output_names, rounded, rule_copies, tuned_texts


@dataclass
class TuneResult:
    values: np.ndarray                   # the best candidate, as the optimiser found it
    written: dict[str, float]            # parameter → value written into the tuned files
    hierarchy: Path                      # DIR/rules/<hierarchy>.yaml
    records: dict[str, list[Record]]     # start/train, tuned/train, start/validation, tuned/validation
    files: dict[str, Path]


def tune_hierarchy(setup: Setup, out: Path, backend: Backend, *, force: bool = False,
                   on_generation: Hook | None = None, on_run: Callable[[], None] | None = None) -> TuneResult:
    folder = OutputFolder(out, force=force, inputs=tuple(Path(p) for p in setup.inputs))
    tuner = Tuner(setup, backend, out, force=force, on_generation=on_generation, on_run=on_run)
    own = tuner.checkpoint.final.get("files", {})      # written by this very tune before an interrupt
    folder.check([n for n in output_names(setup) if not _is_own(folder.root / n, own.get(n))])
    best = tuner.run()
    texts, changes = tuned_texts(setup, best)
    hierarchy = _write_rules(folder, setup, texts, own)
    tuner.checkpoint.final["files"] = {f"{RULES_FOLDER}/{name}": _sha(text) for name, text in texts.items()}
    tuner.save()
    load_hierarchy(hierarchy)                # the written files load (a guard: rewrite keeps them valid)
    start_train = tuner.checkpoint.evaluations[key_of(setup.space.start)]
    records = {
        "start/train": [Record(**r) for r in start_train["records"]] if "records" in start_train else [],
        "tuned/train": tuner.closing("tuned/train", setup.train, hierarchy),
        "start/validation": tuner.closing("start/validation", setup.validation, None),
        "tuned/validation": tuner.closing("tuned/validation", setup.validation, hierarchy),
    }
    scores = {name: score(r, setup.tune.objective) for name, r in records.items() if r}  # type: ignore[arg-type]
    written = {p.name: float(t) for p, t in zip(setup.space.parameters, rounded(setup.space, best))}
    files = write_report(folder, setup, tuner.checkpoint, written, records, scores, changes, tuner.elapsed())
    return TuneResult(best, written, hierarchy, records, files)


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _is_own(path: Path, digest: str | None) -> bool:
    """A file this tune wrote itself (before an interrupt): resuming may replace it."""
    return digest is not None and path.is_file() and not path.is_symlink() and \
        hashlib.sha256(path.read_bytes()).hexdigest() == digest


def _write_rules(folder: OutputFolder, setup: Setup, texts: dict[str, str], own: dict[str, str]) -> Path:
    names = rule_copies(setup)
    for name, text in texts.items():
        target = f"{RULES_FOLDER}/{name}"
        if _is_own(folder.root / target, own.get(target)) and own[target] == _sha(text):
            continue                     # already there, as this tune wrote it
        folder.write_text(target, text)
    path = folder.root / RULES_FOLDER / names["hierarchy"]
    if not path.is_file():  # pragma: no cover - written just above
        raise OutputError(f"{path}: was not written")
    return path
