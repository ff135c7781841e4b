"""``--set path=value`` overrides of a loaded world file, applied before validation.

``robot.start.x=0.5`` replaces the value at that path; the value is read as YAML, so
``0.5`` is a number, ``[left, top]`` a list and ``{x: 1, y: 2}`` a mapping. Only paths
that exist in the file can be set, so a typo never silently adds a key; the one
exception is a key the schema knows that the file left out, which may be added to an
existing mapping when the schema (validated afterwards) accepts it. A list item is named
by its index (from 0) or, when its items are mappings with a ``name``, by that name
(``tables.Table 1.rows.0``). The same machinery changes rule files and the hierarchy
(``--set rules.navigation.constants.L3=18``, scenarios/prepare.py); ``prefix`` is the part
of the user's item already consumed, so that every message quotes the item as typed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import yaml

from fuzzyspec.errors import Location, Problem, SpecError, did_you_mean
from fuzzyspec.limits import shorten
from fuzzyspec.source import Document, check_limits, read_document

# (path parts, the node now at that path or None) → the parts to set; see apply_overrides.
Redirect = Callable[[list[Any], Any], list[Any]]


def parse_override(text: str, shown: str | None = None) -> tuple[list[str], Any]:
    """``"a.b.c=1.5"`` → (["a", "b", "c"], 1.5); SpecError (naming ``shown``) on a malformed item."""
    where = Location(f"--set {_one_line(shown or text)}")
    if len(text) > MAX_ITEM_CHARS:
        raise SpecError.at(where, f"{len(text):,} characters; a --set item has at most {MAX_ITEM_CHARS:,}")
    if "=" not in text:
        raise SpecError.at(where, "expected path=value, e.g. robot.start.x=0.5")
    path_text, value_text = text.split("=", 1)
    parts = path_text.strip().split(".")
    if not path_text.strip() or any(not p for p in parts):
        raise SpecError.at(where, f"'{path_text}' is not a dotted path such as robot.start.x")
    check_limits(value_text, f"--set {shorten(shown or text)}")  # the file limits (nesting, aliases, tags), before PyYAML recurses
    value = _read_value(value_text, where) if value_text.strip() else None
    if value is None:
        raise SpecError.at(where, "the value is empty")
    return parts, value


# A --set value is one small YAML value: bounded before it is read, so that neither deep
# nesting (the composer recurses) nor aliases (a "billion laughs") can cost more than its text.
MAX_ITEM_CHARS = 10_000
MAX_VALUE_DEPTH = 32
# YAML 1.1 (PyYAML) reads 1e9 as a string; on a command line it can only mean the number.
_FLOAT_1_2 = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+")


def _read_value(value_text: str, where: Location) -> Any:
    depth = 0
    try:
        for event in yaml.parse(value_text, Loader=yaml.SafeLoader):  # events: no recursion
            if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                raise SpecError.at(where, "anchors and aliases (&, *) are not allowed in a --set value")
            if isinstance(event, yaml.CollectionStartEvent):
                depth += 1
                if depth > MAX_VALUE_DEPTH:
                    raise SpecError.at(where, f"the value nests deeper than {MAX_VALUE_DEPTH} lists or mappings")
            elif isinstance(event, yaml.CollectionEndEvent):
                depth -= 1
        value = yaml.safe_load(value_text)
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or "not valid YAML"
        raise SpecError.at(where, f"cannot read the value '{_one_line(value_text)}' as YAML ({problem})") from None
    if isinstance(value, str) and _FLOAT_1_2.fullmatch(value_text.strip()):
        return float(value)
    return value


def _one_line(text: str) -> str:
    """A --set item as it may be quoted in a one-line message (control characters escaped, cut short)."""
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
    return text if len(text) <= 200 else text[:200] + f"... ({len(text):,} characters)"


def apply_overrides(data: dict[str, Any], items: list[str], *, prefix: str = "",
                    redirect: Redirect | None = None, may_add: bool = True) -> dict[tuple, str]:
    """Apply each ``path=value`` to ``data`` in place; returns {data path: item text as typed}.

    ``redirect`` may turn a path into a longer one (``constants.L3`` → ``constants.L3.value``).
    With ``may_add=False`` every key must already exist (in a rule file a new key under
    ``constants`` would be a constant nothing uses: a typo must not pass as a change).
    Raises :class:`SpecError` naming the ``--set`` item for an unknown path.
    """
    applied: dict[tuple, str] = {}
    for text in items:
        shown = prefix + text
        parts, value = parse_override(text, shown)
        where = Location(f"--set {_one_line(shown)}")
        if redirect is not None:
            parts = redirect(list(parts), _existing(data, parts))
        node: Any = data
        path: list[Any] = []
        for i, part in enumerate(parts):
            last = i == len(parts) - 1
            key = _key_in(node, part, path, where, may_add=last and may_add)
            path.append(key)
            if last:
                node[key] = value
            else:
                node = node[key]
        applied[tuple(path)] = shown
    return applied


def _existing(data: Any, parts: list[str]) -> Any:
    """The node at ``parts`` if the path exists as written, else None."""
    node = data
    for part in parts:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return None
    return node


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
        named = [str(item["name"]) for item in node if isinstance(item, dict) and "name" in item]
        if part in named:
            return named.index(part)
        by_name = f", or by name: {', '.join(repr(n) for n in named)}" if named else ""
        raise SpecError.at(where, f"'{part}' is not an index of {here}{did_you_mean(part, named)} "
                                  f"(a list of {len(node)} items: 0..{len(node) - 1}{by_name})")
    raise SpecError.at(where, f"{here} is a single value ({node!r}), it has no '{part}'")


@dataclass
class OverriddenDocument(Document):
    """A document some of whose values came from ``--set``: problems there point at the ``--set``."""

    overridden: dict[tuple, str] = field(default_factory=dict)

    def overrides(self, path) -> bool:
        """Whether the value at ``path`` (or a mapping holding it) was given by ``--set``."""
        path = tuple(path)
        return any(path[: len(where)] == where for where in self.overridden)

    def location(self, path, *, key: bool = False) -> Location:
        path = tuple(path)
        for where, text in self.overridden.items():
            if path[: len(where)] == where:
                return Location(f"--set {text}")
        return super().location(path, key=key)

    def problem(self, path, message: str, *, key: bool = False) -> Problem:
        path = tuple(path)
        below = [text for where, text in self.overridden.items() if where[: len(path)] == path and where != path]
        if below:
            message += " (after --set " + ", --set ".join(below) + ")"
        return Problem(self.location(path, key=key), message)


def read_with_overrides(path: str | Path, items: Sequence[str], prefix: str) -> Document:
    """A rule or hierarchy file's document with ``items`` applied; every key must exist,
    ``constants.NAME`` means its value, and a problem an item causes points at the ``--set``."""
    doc = read_document(path)
    if not items:
        return doc
    if not isinstance(doc.data, dict):
        raise SpecError([doc.problem((), "not a mapping of keys, so --set cannot change it")])
    applied = apply_overrides(doc.data, list(items), prefix=prefix, redirect=constant_value_path, may_add=False)
    return OverriddenDocument(doc.file, doc.data, doc.value_positions, doc.key_positions, overridden=applied)


def constant_value_path(parts: list[Any], node: Any) -> list[Any]:
    """``constants.L3`` means ``constants.L3.value`` when L3 is written as ``{value: …, unit: …}``
    (setting the whole mapping would drop the constant's unit and note)."""
    if len(parts) == 2 and parts[0] == "constants" and isinstance(node, dict) and "value" in node:
        return parts + ["value"]
    return parts
