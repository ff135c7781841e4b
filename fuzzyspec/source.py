"""Read YAML while remembering where every key and value stands in the file.

PyYAML's ``safe_load`` throws the positions away, and pydantic reports errors by
path (``inputs → theta → terms → Z → b``). A :class:`Document` keeps both the plain
data and a map from each path to its line and column, so any later check can say
``file:line:column``. Duplicate keys, which PyYAML silently overwrites, are errors.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Hashable

import yaml
from yaml.constructor import SafeConstructor

from .errors import Location, Problem, SpecError

PathKey = tuple[Hashable, ...]

_MERGE_TAG = "tag:yaml.org,2002:merge"


# libyaml's parser when PyYAML was built with it (about 10× faster), else pure Python.
_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_BaseLoader):  # type: ignore[misc, valid-type]
    """SafeLoader with YAML 1.2 booleans: only true/false are booleans.

    Under YAML 1.1 rules ``on``, ``off``, ``yes``, ``no`` are booleans, so a term named
    ``on`` or a label ``no`` would silently become True/False.
    """


_Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool",
    re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"),
)


@dataclass
class Document:
    """Plain YAML data plus the position of every value (and every mapping key)."""

    file: str
    data: Any
    value_positions: dict[PathKey, tuple[int, int]] = field(default_factory=dict)
    key_positions: dict[PathKey, tuple[int, int]] = field(default_factory=dict)

    def location(self, path: PathKey, *, key: bool = False) -> Location:
        """Where ``path`` stands; falls back to the nearest enclosing node.

        With ``key=True`` the mapping key is preferred over its value (the right place to
        point at for an unknown or misspelt key).
        """
        path = tuple(path)
        while True:
            if key and path in self.key_positions:
                line, col = self.key_positions[path]
                return Location(self.file, line, col)
            if path in self.value_positions:
                line, col = self.value_positions[path]
                return Location(self.file, line, col)
            if not path:
                return Location(self.file)
            path = path[:-1]

    def problem(self, path: PathKey, message: str, *, key: bool = False) -> Problem:
        return Problem(self.location(path, key=key), message)


def read_document(path: str | Path, *, display_name: str | None = None) -> Document:
    """Read a YAML file; raise :class:`SpecError` on a missing file or bad syntax."""
    name = display_name or str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError.at(Location(name), "no such file") from None
    except IsADirectoryError:
        raise SpecError.at(Location(name), "is a directory, not a YAML file") from None
    except UnicodeDecodeError as exc:
        raise SpecError.at(Location(name), f"not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise SpecError.at(Location(name), f"cannot be read: {exc.strerror}") from None
    return parse_document(text, name)


def parse_document(text: str, file: str = "<string>") -> Document:
    """Parse YAML text into a :class:`Document`."""
    try:
        root = yaml.compose(text, Loader=_Loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = Location(file, mark.line + 1, mark.column + 1) if mark else Location(file)
        what = " ".join(p for p in (exc.context, exc.problem) if p)
        raise SpecError.at(where, f"YAML syntax error: {what}") from None
    except yaml.YAMLError as exc:
        raise SpecError.at(Location(file), f"YAML error: {exc}") from None
    doc = Document(file=file, data=None)
    if root is None:
        raise SpecError.at(Location(file), "the file is empty")
    builder = _Builder(doc)
    doc.data = builder.build(root, ())
    if builder.problems:
        raise SpecError(builder.problems)
    return doc


class _Builder:
    """Turns a composed node tree into plain data, recording positions on the way."""

    def __init__(self, doc: Document):
        self.doc = doc
        self.scalars = SafeConstructor()
        self.problems: list[Problem] = []

    def _mark(self, node: yaml.Node) -> tuple[int, int]:
        return node.start_mark.line + 1, node.start_mark.column + 1

    def build(self, node: yaml.Node, path: PathKey) -> Any:
        self.doc.value_positions.setdefault(path, self._mark(node))
        if isinstance(node, yaml.MappingNode):
            return self._mapping(node, path)
        if isinstance(node, yaml.SequenceNode):
            return [self.build(item, path + (i,)) for i, item in enumerate(node.value)]
        return self.scalars.construct_object(node, deep=True)

    def _mapping(self, node: yaml.MappingNode, path: PathKey) -> dict[Any, Any]:
        result: dict[Any, Any] = {}
        first_line: dict[Any, int] = {}
        merged: list[dict[Any, Any]] = []
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                merged.extend(self._merged(value_node, path))
                continue
            key = self.scalars.construct_object(key_node, deep=True)
            line, col = self._mark(key_node)
            if isinstance(key, (list, dict)):
                self.problems.append(
                    Problem(Location(self.doc.file, line, col), "a mapping key must be a plain value")
                )
                continue
            if key in first_line:
                self.problems.append(
                    Problem(
                        Location(self.doc.file, line, col),
                        f"duplicate key '{key}' (first given on line {first_line[key]})",
                    )
                )
                continue
            first_line[key] = line
            self.doc.key_positions[path + (key,)] = (line, col)
            result[key] = self.build(value_node, path + (key,))
        for source in merged:  # YAML merge keys: the mapping's own keys win
            for key, value in source.items():
                result.setdefault(key, value)
        return result

    def _merged(self, value_node: yaml.Node, path: PathKey) -> list[dict[Any, Any]]:
        """The mappings named by a merge key (``<<: *defaults`` or ``<<: [*a, *b]``)."""
        sources = value_node.value if isinstance(value_node, yaml.SequenceNode) else [value_node]
        mappings = []
        for source in sources:
            if isinstance(source, yaml.MappingNode):
                mappings.append(self._mapping(source, path))
            else:
                line, col = self._mark(source)
                self.problems.append(
                    Problem(Location(self.doc.file, line, col), "'<<' must merge a mapping")
                )
        return mappings
