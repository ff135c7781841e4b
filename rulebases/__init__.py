"""The built-in rule files of the diagnostic robot, and examples of the rule language,
shipped inside the package.

``builtin:NAME`` anywhere a rule file is expected means ``NAME.yaml`` from here, so
the CLI finds them from any working directory and in a plain ``pip install``. This
folder and ``examples/`` are registered with :mod:`fuzzyspec.builtins` through the entry
points ``fuzzyspec.rule_files`` in pyproject.toml, so ``fuzzyspec.load("builtin:navigation")``
and ``fuzzyspec.load("builtin:tipper")`` find them too (no example shares a robot file's name).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from fuzzyspec import builtins

BUILTIN_PREFIX = builtins.PREFIX


def directory() -> Path:
    """The folder holding the built-in rule files (inside the installed package)."""
    return Path(str(resources.files(__name__)))


def names() -> list[str]:
    """Names of the built-in rule files, without ``.yaml``."""
    return sorted(p.stem for p in directory().glob("*.yaml"))


def rule_files() -> list[Path]:
    """Every built-in rule file, sorted by name."""
    return sorted(directory().glob("*.yaml"))


def examples_directory() -> Path:
    """The folder holding the examples of the rule language (a second ``builtin:`` folder)."""
    return directory() / "examples"


def example_names() -> list[str]:
    """The examples of the rule language (``examples/``): not part of the robot's
    controller, so neither ``names()`` nor ``plot surfaces`` without files lists them."""
    return sorted(p.stem for p in examples_directory().glob("*.yaml"))


def example_files() -> list[Path]:
    return sorted(examples_directory().glob("*.yaml"))


def resolve(reference: str | Path, *, relative_to: Path | None = None) -> Path:
    """A path for ``builtin:NAME`` or a file path (relative paths against ``relative_to``).

    Raises :class:`fuzzyspec.builtins.BuiltinNotFound` for a name no package ships.
    """
    return builtins.resolve_reference(reference, relative_to)


def tune_directory() -> Path:
    """The folder holding the shipped tune files (``fuzzy-diag tune builtin:NAME``; not rule files)."""
    return directory() / "tune"
