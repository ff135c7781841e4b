"""The built-in scenario files, shipped inside the package.

``builtin:NAME`` names one of them by its file stem (``builtin:static_obstacle``) or by
its path below this folder without ``.yaml`` (``builtin:paper/static-1``).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from fuzzyspec import builtins

BUILTIN_PREFIX = builtins.PREFIX


def directory() -> Path:
    return Path(str(resources.files(__package__)))


def scenario_files() -> list[Path]:
    """Every built-in scenario, sorted by its path below the scenarios folder."""
    root = directory()
    return sorted((p for p in root.rglob("*.yaml") if builtins.inside(root, p)),
                  key=lambda p: p.relative_to(root).as_posix())


def names() -> list[str]:
    root = directory()
    return [p.relative_to(root).with_suffix("").as_posix() for p in scenario_files()]


def resolve(reference: str | Path) -> Path:
    """The file for ``builtin:NAME``; any other reference is returned as a path.

    Raises ``LookupError`` for an unknown or ambiguous built-in name.
    """
    text = str(reference)
    if not text.startswith(BUILTIN_PREFIX):
        return Path(text).expanduser()
    try:
        name = builtins.check_name(text[len(BUILTIN_PREFIX):])  # never a file outside the package
    except builtins.BuiltinNotFound as exc:
        raise LookupError(str(exc)) from None
    root = directory()
    exact = root / f"{name}.yaml"
    if exact.is_file():
        try:
            return builtins.check_inside(root, exact, BUILTIN_PREFIX + name)
        except builtins.BuiltinNotFound as exc:
            raise LookupError(str(exc)) from None
    matches = [p for p in scenario_files() if p.stem == name]
    if len(matches) == 1:
        return matches[0]
    if not matches:
        raise LookupError(f"no built-in scenario '{name}'; built-ins are: {', '.join(names())}")
    raise LookupError(f"'{name}' names several built-in scenarios: {', '.join(p.relative_to(root).with_suffix('').as_posix() for p in matches)}")
