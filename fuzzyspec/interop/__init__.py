"""Export rule files to, and import them from, fuzzylite's FLL and MATLAB's FIS formats.

    >>> from fuzzyspec import interop
    >>> text = interop.export_text(fuzzyspec.load("navigation.yaml"), "fll")
    >>> yaml_text = interop.import_text(text, "fll", file="navigation.fll")

Export refuses, with the place in the rule file, whatever the target cannot say
exactly; import refuses, with ``file:line``, whatever it does not understand. Both
directions are described in ``docs/interop.md``.
"""

from __future__ import annotations

from pathlib import Path

from ..inference import FuzzySystem
from ..loader import load
from .fis import export_fis, import_fis
from .fll import export_fll, import_fll

FORMATS = {"fll": (export_fll, import_fll), "fis": (export_fis, import_fis)}

__all__ = ["FORMATS", "export_fis", "export_fll", "export_file", "export_text", "format_of", "import_file", "import_fis", "import_fll", "import_text"]


def export_text(fis: FuzzySystem, to: str) -> str:
    """The rule file in format ``to`` ("fll" or "fis")."""
    return FORMATS[_known(to)][0](fis)


def export_file(path: str | Path, to: str) -> str:
    """Load a rule file and return its text in format ``to``."""
    return export_text(load(path), to)


def import_text(text: str, kind: str, file: str = "<input>") -> str:
    """YAML text of a rule file from FLL or FIS text (checked by the loader)."""
    return FORMATS[_known(kind)][1](text, file)


def import_file(path: str | Path) -> str:
    """YAML text of a rule file from a ``.fll`` or ``.fis`` file (by its suffix)."""
    path = Path(path)
    return import_text(path.read_text(encoding="utf-8"), format_of(path), str(path))


def format_of(path: str | Path) -> str:
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        raise ValueError(f"{path}: cannot tell the format from the suffix '.{suffix}' (expected .fll or .fis)")
    return suffix


def _known(kind: str) -> str:
    if kind not in FORMATS:
        raise ValueError(f"unknown format '{kind}' (expected {' or '.join(FORMATS)})")
    return kind
