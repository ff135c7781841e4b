"""Read YAML while remembering where every key and value stands in the file.

PyYAML's ``safe_load`` throws the positions away, and pydantic reports errors by
path (``inputs → theta → terms → Z → b``). A :class:`Document` keeps both the plain
data and a map from each path to its line and column, so any later check can say
``file:line:column``. Duplicate keys, which PyYAML silently overwrites, are errors.

Before anything is built, one pass over the parser's events enforces the limits of
:mod:`fuzzyspec.limits` (nesting depth, the number of values after aliases expand, no
recursive alias, no explicit tag), so an alias bomb is refused at the alias that
crosses the limit, in milliseconds, and the recursive builder below never goes deep.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Hashable

import yaml
from yaml.constructor import SafeConstructor

from .errors import Location, Problem, SpecError
from .limits import MAX_FILE_BYTES, MAX_YAML_DEPTH, MAX_YAML_VALUES, shorten

PathKey = tuple[Hashable, ...]

_MERGE_TAG = "tag:yaml.org,2002:merge"


# libyaml's parser when PyYAML was built with it (about 10× faster), else pure Python.
_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_BaseLoader):  # type: ignore[misc, valid-type]
    """SafeLoader with YAML 1.2 booleans and exponents: only true/false are booleans, and
    ``1e-3`` is a number.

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
# YAML 1.2 also reads 1e5, 2.5e-3 and 1E+9 as numbers (YAML 1.1 wants a dot and a signed
# exponent), so an author's 1e-3 is the number it looks like, not text to be refused.
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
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
    """Read a YAML file; raise :class:`SpecError` on a missing file, bad bytes or bad syntax.

    At most :data:`~fuzzyspec.limits.MAX_FILE_BYTES` are read, so a huge file (or a
    device that never ends) costs no more than a file at the limit.
    """
    name = display_name or str(path)
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise SpecError.at(Location(name), "no such file") from None
    except IsADirectoryError:
        raise SpecError.at(Location(name), "is a directory, not a YAML file") from None
    except OSError as exc:
        raise SpecError.at(Location(name), f"cannot be read: {exc.strerror}") from None
    if len(data) > MAX_FILE_BYTES:
        raise SpecError.at(_byte_location(name, data, MAX_FILE_BYTES), _too_long())
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = data[exc.start]
        raise SpecError.at(_byte_location(name, data, exc.start),
                           f"not UTF-8 text: byte 0x{bad:02x} ({exc.reason})") from None
    return parse_document(text, name)


def _too_long() -> str:
    return f"the file goes on past {MAX_FILE_BYTES:,} bytes, the largest a file may be (docs/rule-files.md, Limits)"


def _byte_location(file: str, data: bytes, offset: int) -> Location:
    """Line and column (in characters) of byte ``offset`` of UTF-8 ``data``."""
    line_start = data.rfind(b"\n", 0, offset) + 1
    column = len(data[line_start:offset].decode("utf-8", errors="replace")) + 1
    return Location(file, data.count(b"\n", 0, offset) + 1, column)


def _text_location(file: str, text: str, offset: int) -> Location:
    """Line and column of character ``offset`` of ``text``."""
    return Location(file, text.count("\n", 0, offset) + 1, offset - (text.rfind("\n", 0, offset) + 1) + 1)


def parse_document(text: str, file: str = "<string>") -> Document:
    """Parse YAML text into a :class:`Document`."""
    check_limits(text, file)
    try:
        root = yaml.compose(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        raise _syntax_error(exc, text, file) from None
    doc = Document(file=file, data=None)
    if root is None:
        raise SpecError.at(Location(file), "the file is empty")
    builder = _Builder(doc)
    doc.data = builder.build(root, ())
    if builder.problems:
        raise SpecError(builder.problems)
    return doc


def check_limits(text: str, file: str = "<string>") -> None:
    """Refuse, with its place, YAML that breaks a limit of :mod:`fuzzyspec.limits`.

    One pass over the parser's events, before anything is composed: the expanded size
    of each anchored node is known when its alias is met, so an alias bomb costs only
    the events of the text itself.
    """
    if len(text) > MAX_FILE_BYTES:
        raise SpecError.at(_text_location(file, text, MAX_FILE_BYTES), _too_long())
    open_nodes: list[list] = []               # per open collection: [values inside, height below, anchor]
    sizes: dict[str, tuple[int, int]] = {}    # anchor -> (values, height) of its finished node
    total = 0
    try:
        for event in yaml.parse(text, Loader=_Loader):
            if isinstance(event, yaml.AliasEvent):
                if event.anchor not in sizes:
                    if any(node[2] == event.anchor for node in open_nodes):
                        raise _refused(file, event, f"the alias *{event.anchor} stands inside the node it names "
                                                    "(a recursive structure, or a merge key that merges itself)")
                    continue  # an undefined alias: the composer says so, with its place
                count, height = sizes[event.anchor]
            elif isinstance(event, (yaml.ScalarEvent, yaml.CollectionStartEvent)):
                if event.tag is not None and not (isinstance(event, yaml.ScalarEvent) and event.tag == "!"):
                    raise _refused(file, event, f"YAML tag '{shorten(event.tag, 40)}': tags are not part of the language; "
                                                "write the plain value")
                if isinstance(event, yaml.CollectionStartEvent):
                    if len(open_nodes) >= MAX_YAML_DEPTH:
                        raise _refused(file, event, f"nested more than {MAX_YAML_DEPTH} levels deep, the most a file may nest "
                                                    "(docs/rule-files.md, Limits)")
                    open_nodes.append([1, 1, event.anchor])
                    total += 1
                    continue
                count, height = 1, 1
                if event.anchor is not None:
                    sizes[event.anchor] = (1, 1)
            elif isinstance(event, yaml.CollectionEndEvent):
                count, height, anchor = open_nodes.pop()
                if anchor is not None:
                    sizes[anchor] = (count, height)
                if open_nodes:
                    open_nodes[-1][0] += count
                    open_nodes[-1][1] = max(open_nodes[-1][1], height + 1)
                continue
            else:
                continue
            total += count
            if total > MAX_YAML_VALUES:
                raise _refused(file, event, f"more than {MAX_YAML_VALUES:,} values (counting what aliases repeat), "
                                            "the most a file may hold (docs/rule-files.md, Limits)")
            if len(open_nodes) + height > MAX_YAML_DEPTH:
                raise _refused(file, event, f"the alias *{event.anchor} nests more than {MAX_YAML_DEPTH} levels deep, "
                                            "the most a file may nest (docs/rule-files.md, Limits)")
            if open_nodes:
                open_nodes[-1][0] += count
                open_nodes[-1][1] = max(open_nodes[-1][1], height + 1)
    except yaml.YAMLError as exc:
        raise _syntax_error(exc, text, file) from None


def _refused(file: str, event: yaml.Event, message: str) -> SpecError:
    mark = event.start_mark
    return SpecError.at(Location(file, mark.line + 1, mark.column + 1), message)


def _syntax_error(exc: yaml.YAMLError, text: str, file: str) -> SpecError:
    """A parser's error as one located problem (a bad character is placed by its offset)."""
    if isinstance(exc, yaml.reader.ReaderError):
        code = exc.character if isinstance(exc.character, int) else ord(str(exc.character)[:1] or "\0")
        return SpecError.at(_text_location(file, text, exc.position),
                            f"character U+{code:04X} is not allowed in a YAML file (NUL and other control characters are refused)")
    if isinstance(exc, yaml.MarkedYAMLError):
        mark = exc.problem_mark or exc.context_mark
        where = Location(file, mark.line + 1, mark.column + 1) if mark else Location(file)
        what = " ".join(p for p in (exc.context, exc.problem) if p)
        return SpecError.at(where, f"YAML syntax error: {what}")
    return SpecError.at(Location(file, 1, 1), f"YAML error: {exc}")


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
        return self._scalar(node)

    def _scalar(self, node: yaml.Node) -> Any:
        """A scalar's value; one that cannot be read (a date such as 2024-13-45, an integer
        of thousands of digits) is a located problem, not an exception."""
        try:
            return self.scalars.construct_object(node, deep=True)
        except (yaml.YAMLError, ValueError, OverflowError, TypeError) as exc:
            line, col = self._mark(node)
            reason = getattr(exc, "problem", None) or str(exc)
            self.problems.append(Problem(Location(self.doc.file, line, col),
                                         f"cannot read the value {shorten(str(node.value))!r}: {shorten(reason, 100)}"))
            return None

    def _mapping(self, node: yaml.MappingNode, path: PathKey) -> dict[Any, Any]:
        result: dict[Any, Any] = {}
        first_line: dict[Any, int] = {}
        merged: list[dict[Any, Any]] = []
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG:
                merged.extend(self._merged(value_node, path))
                continue
            key = self._scalar(key_node) if isinstance(key_node, yaml.ScalarNode) else [key_node]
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
