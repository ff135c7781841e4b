"""``--set path=value`` overrides of a loaded world file, applied before validation.

``robot.start.x=0.5`` replaces the value at that path; the value is read as YAML, so
``0.5`` is a number, ``[left, top]`` a list and ``{x: 1, y: 2}`` a mapping. Only paths
that exist in the file can be set, so a typo never silently adds a key; the one
exception is a key the schema knows that the file left out, which may be added to an
existing mapping when the schema (validated afterwards) accepts it.
"""

from __future__ import annotations

from typing import Any

import yaml

from fuzzyspec.errors import Location, SpecError, did_you_mean


def parse_override(text: str) -> tuple[list[str], Any]:
    """``"a.b.c=1.5"`` → (["a", "b", "c"], 1.5); SpecError on a malformed item."""
    where = Location(f"--set {text}")
    if "=" not in text:
        raise SpecError.at(where, "expected path=value, e.g. robot.start.x=0.5")
    path_text, value_text = text.split("=", 1)
    parts = path_text.strip().split(".")
    if not path_text.strip() or any(not p for p in parts):
        raise SpecError.at(where, f"'{path_text}' is not a dotted path such as robot.start.x")
    try:
        value = yaml.safe_load(value_text) if value_text.strip() else None
    except yaml.YAMLError:
        raise SpecError.at(where, f"cannot read the value '{value_text}' as YAML") from None
    if value is None:
        raise SpecError.at(where, "the value is empty")
    return parts, value


def apply_overrides(data: dict[str, Any], items: list[str]) -> dict[tuple, str]:
    """Apply each ``path=value`` to ``data`` in place; returns {data path: item text}.

    Raises :class:`SpecError` naming the ``--set`` item for an unknown path.
    """
    applied: dict[tuple, str] = {}
    for text in items:
        parts, value = parse_override(text)
        where = Location(f"--set {text}")
        node: Any = data
        path: list[Any] = []
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            key = _key_in(node, part, path, where, may_add=last)
            path.append(key)
            if last:
                node[key] = value
            else:
                node = node[key]
        applied[tuple(path)] = text
    return applied


def _key_in(node: Any, part: str, path: list[Any], where: Location, *, may_add: bool) -> Any:
    here = ".".join(str(p) for p in path) or "the top level"
    if isinstance(node, dict):
        if part in node:
            return part
        if may_add:
            return part  # a new key: the schema decides whether it is allowed
        raise SpecError.at(where, f"unknown key '{part}' in {here}{did_you_mean(part, [str(k) for k in node])}; "
                                  f"it has {', '.join(str(k) for k in node) or 'no keys'}")
    if isinstance(node, list):
        if part.lstrip("-").isdigit() and 0 <= int(part) < len(node):
            return int(part)
        raise SpecError.at(where, f"'{part}' is not an index of {here} (a list of {len(node)} items: 0..{len(node) - 1})")
    raise SpecError.at(where, f"{here} is a single value ({node!r}), it has no '{part}'")
