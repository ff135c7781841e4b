"""The checkpoint of a tune: every candidate evaluated so far, and each generation's figures.

A candidate is keyed by the exact values it ran with (the floats' hex forms), so a
resumed tune replays its optimiser from the same seed and finds each generation already
run here: it continues where it stopped and ends exactly where an uninterrupted run ends.
The checkpoint is valid only for the same tune file and the same input files (their
sha256 are in it); one from anything else is refused unless ``--force`` starts afresh.
Written after every generation, through fuzzyspec/output_files.py (write, then rename),
so an interrupt never leaves half a checkpoint.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from fuzzyspec.output_files import OutputFolder

NAME = "checkpoint.json"
FORMAT = 1


def key_of(x: Sequence[float]) -> str:
    return " ".join(float(v).hex() for v in x)


class StaleCheckpoint(Exception):
    """The output folder holds a checkpoint of another tune or of other input files."""


@dataclass
class Checkpoint:
    identity: dict[str, Any]                                 # tune file and inputs, by sha256
    evaluations: dict[str, dict] = field(default_factory=dict)
    generations: list[dict] = field(default_factory=list)
    final: dict[str, dict] = field(default_factory=dict)    # the closing evaluations by name
    elapsed_s: float = 0.0                                   # wall time spent before this session

    def to_json(self) -> str:
        return json.dumps({"format": FORMAT, "identity": self.identity, "elapsed_s": self.elapsed_s,
                           "generations": self.generations, "final": self.final,
                           "evaluations": self.evaluations}, indent=1) + "\n"

    def save(self, folder: OutputFolder) -> None:
        folder.write_text(NAME, self.to_json())

    @classmethod
    def load_or_new(cls, root: Path, identity: dict[str, Any], *, force: bool) -> "Checkpoint":
        """The folder's checkpoint when it belongs to this tune; a new one otherwise (or refused)."""
        path = Path(root) / NAME
        if not path.is_file() or path.is_symlink():
            return cls(identity)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            data = None
        if isinstance(data, dict) and data.get("format") == FORMAT and data.get("identity") == identity:
            return cls(identity, data["evaluations"], data["generations"], data.get("final", {}),
                       float(data.get("elapsed_s", 0.0)))
        if force:
            return cls(identity)
        raise StaleCheckpoint(f"{path}: a checkpoint of another tune, or of input files that have changed since; "
                              "not resuming from it (give --force to start afresh and replace it)")

    def best(self) -> tuple[str, dict] | None:
        """The evaluated candidate with the lowest objective (the first one on a tie)."""
        ranked = [(entry["objective"], i, k) for i, (k, entry) in enumerate(self.evaluations.items())
                  if "error" not in entry]
        if not ranked:
            return None
        _, _, k = min(ranked)
        return k, self.evaluations[k]

    def best_values(self) -> np.ndarray | None:
        found = self.best()
        return None if found is None else np.array(found[1]["x"], float)
