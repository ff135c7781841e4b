"""``builtin:NAME``: rule files a package ships, found by name from any directory.

fuzzyspec ships no rule files and imports no application. A package that ships rule
files names their folder in its metadata, under the entry-point group
``fuzzyspec.rule_files``; fuzzy-diag's ``pyproject.toml`` has::

    [project.entry-points."fuzzyspec.rule_files"]
    fuzzy_diag = "fuzzy_diag.rulebases:directory"

so that ``fuzzyspec.load("builtin:navigation")`` works in a fresh interpreter after
``pip install``, whatever was imported before. (A registration done when the
application's package is imported would make ``builtin:`` depend on import order.)
A program can add a folder of its own with :func:`register_folder`.

A name is a file stem, optionally below sub-folders (``paper/static-1``); it never
leaves its folder: no ``..``, no absolute paths, no leading dot, no control characters
(NUL, newline), and a file or sub-folder that is a symbolic link pointing out of the
folder is not a built-in (:func:`inside`).
"""

from __future__ import annotations

import functools
import re
from importlib import metadata
from pathlib import Path
from types import ModuleType
from typing import Callable, Iterable

from .errors import Location, Problem, SpecError, did_you_mean

PREFIX = "builtin:"
ENTRY_POINT_GROUP = "fuzzyspec.rule_files"
_NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*(/[A-Za-z0-9_][A-Za-z0-9_.-]*)*$")

_registered: list[Path] = []


class BuiltinNotFound(SpecError, LookupError):
    """``builtin:NAME`` names no shipped file (the message lists the ones that exist)."""

    def __init__(self, reference: str, message: str):
        super().__init__([Problem(Location(reference), message)])


def is_builtin(reference: str | Path) -> bool:
    return isinstance(reference, str) and reference.startswith(PREFIX)


def register_folder(folder: str | Path) -> None:
    """Make the ``*.yaml`` files in ``folder`` available as ``builtin:NAME``."""
    path = Path(folder)
    if path not in _registered:
        _registered.append(path)


@functools.lru_cache(maxsize=1)
def _entry_point_folders() -> tuple[Path, ...]:
    folders = []
    for entry in metadata.entry_points(group=ENTRY_POINT_GROUP):
        folders.append(_folder_of(entry.load()))
    return tuple(folders)


def _folder_of(target: Callable[[], str | Path] | ModuleType | str | Path) -> Path:
    if isinstance(target, ModuleType):
        return Path(str(target.__file__)).parent
    if callable(target):
        return Path(target())
    return Path(target)


def folders() -> list[Path]:
    """Every folder searched for ``builtin:`` names: the entry points', then registered ones."""
    return list(dict.fromkeys([*_entry_point_folders(), *_registered]))


def check_name(name: str) -> str:
    """``name`` without ``.yaml`` if it is a safe built-in name, else BuiltinNotFound."""
    name = name.removesuffix(".yaml")
    if not _NAME.fullmatch(name):
        raise BuiltinNotFound(PREFIX + shown(name), "not a built-in name (letters, digits, _ . - and / between "
                              "folder names; a built-in cannot name a file outside its package)")
    return name


def shown(text: str) -> str:
    """``text`` with control characters escaped, so that a message stays one readable line."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def inside(folder: Path, path: Path) -> bool:
    """Whether ``path``, symbolic links followed, lies inside ``folder`` (links followed too)."""
    try:
        path.resolve().relative_to(folder.resolve())
    except (ValueError, OSError, RuntimeError):  # outside, unreadable, or a symlink loop
        return False
    return True


def check_inside(folder: Path, path: Path, reference: str) -> Path:
    """``path`` if it lies inside ``folder``; a link out of it is refused by name."""
    if not inside(folder, path):
        raise BuiltinNotFound(reference, f"{path} is a symbolic link leading out of {folder}; a built-in "
                              f"never names a file outside its package")
    return path


def files(pattern: str = "*.yaml") -> dict[str, Path]:
    """Every built-in file by name (the first folder to ship a name wins in this listing)."""
    found: dict[str, Path] = {}
    for folder in folders():
        for path in sorted(folder.glob(pattern)):
            if inside(folder, path):
                found.setdefault(path.stem, path)
    return found


def names() -> list[str]:
    return sorted(files())


def resolve(reference: str) -> Path:
    """The file ``builtin:NAME`` stands for; BuiltinNotFound if no folder ships it."""
    name = check_name(reference.removeprefix(PREFIX))
    hits = [check_inside(folder, folder / f"{name}.yaml", PREFIX + name)
            for folder in folders() if (folder / f"{name}.yaml").is_file()]
    if len(hits) > 1:
        raise BuiltinNotFound(PREFIX + name, f"shipped twice: {', '.join(map(str, hits))}")
    if not hits:
        known = names()
        raise BuiltinNotFound(PREFIX + name, f"no such built-in rule file{did_you_mean(name, known)}; "
                              f"built-ins are: {', '.join(known) or 'none (no package registers any)'}")
    return hits[0]


def resolve_reference(reference: str | Path, relative_to: str | Path | None = None) -> Path:
    """``builtin:NAME`` → its file; any other reference is a path (relative ones against ``relative_to``)."""
    if is_builtin(reference):
        return resolve(str(reference))
    path = Path(reference).expanduser()
    if not path.is_absolute() and relative_to is not None:
        path = Path(relative_to) / path
    return path


def describe(path: Path, candidates: Iterable[Path] | None = None) -> str:
    """``builtin:NAME`` when ``path`` is a shipped file, else the path as given."""
    for folder in candidates if candidates is not None else folders():
        try:
            relative = Path(path).resolve().relative_to(Path(folder).resolve())
        except ValueError:
            continue
        return PREFIX + relative.with_suffix("").as_posix()
    return str(path)
