"""Tuned values written back into copies of the rule files, readable as before.

Only the numbers change, in place: comments, layout and every other value stay as the
author wrote them. A changed constant's ``note`` gains "tuned from A to B (tune NAME)"
(a constant without a note gets one); a breakpoint or hierarchy value, which has no note,
gets the same words as a comment at the end of its line. The positions come from PyYAML's
composed nodes (start and end of every scalar), so quoted and multi-line notes are
replaced whole.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from typing import Any

import yaml

from fuzzyspec.source import parse_document


@dataclass(frozen=True)
class Change:
    path: tuple[str, ...]     # (constants, L3) or (inputs, theta_fault, terms, Z, a) or (switching, ...)
    old: float
    new: float
    text: str                 # the new value as written


def value_text(value: float, low: float, high: float) -> str:
    """``value`` rounded to 1/10,000 of its range (at least 3 significant digits), as YAML."""
    decimals = max(0, math.ceil(-math.log10((high - low) * 1e-4)))
    magnitude = math.floor(math.log10(abs(value))) if value else 0
    decimals = max(decimals, 2 - magnitude)
    text = f"{value:.{decimals}f}"
    if "." in text:
        text = text.rstrip("0")
        text = text + "0" if text.endswith(".") else text
    return text


def shown(value: float) -> str:
    return f"{value:g}" if abs(value) >= 1e-3 or value == 0 else f"{value:.3g}"


def rewrite(text: str, changes: list[Change], tune_name: str, file: str = "<tuned>") -> str:
    """``text`` with every change applied (see the module doc); checked by reading it back."""
    root = yaml.compose(text)
    edits: list[tuple[int, int, str]] = []
    for change in changes:
        edits.extend(_edits_for(text, root, change, tune_name))
    for start, end, new in sorted(edits, key=lambda e: (e[0], e[1]), reverse=True):
        text = text[:start] + new + text[end:]
    data = parse_document(text, file).data
    for change in changes:
        got = _value(data, change.path)
        if not isinstance(got, (int, float)) or float(got) != float(change.text):  # pragma: no cover - a guard
            raise ValueError(f"{file}: could not rewrite {'.'.join(change.path)} in place")
    return text


def _edits_for(text: str, root: yaml.Node, change: Change, tune_name: str) -> list[tuple[int, int, str]]:
    words = f"tuned from {shown(change.old)} to {change.text} (tune {tune_name})"
    if change.path[0] == "constants" and len(change.path) == 2:
        node = _node(root, change.path)
        if isinstance(node, yaml.ScalarNode):  # NAME: 2.0  →  NAME: {value: ..., note: ...}
            return [(node.start_mark.index, node.end_mark.index, f"{{value: {change.text}, note: {json.dumps(words, ensure_ascii=False)}}}")]
        value = _child(node, "value")
        edits = [(value.start_mark.index, value.end_mark.index, change.text)]
        note = _child(node, "note")
        if note is not None:
            old = note.value.rstrip()
            joined = f"{old}{'' if old.endswith(('.', ';')) else ';'} {words}" if old else words
            edits.append((note.start_mark.index, note.end_mark.index, json.dumps(joined, ensure_ascii=False)))
        elif node.flow_style:
            closing = text.rindex("}", node.start_mark.index, node.end_mark.index)
            edits.append((closing, closing, f", note: {json.dumps(words, ensure_ascii=False)}"))
        else:
            line_end = _line_end(text, value.end_mark.index)
            indent = " " * _key_column(node, "value")
            edits.append((line_end, line_end, f"\n{indent}note: {json.dumps(words, ensure_ascii=False)}"))
        return edits
    node = _node(root, change.path)
    line_end = _line_end(text, node.end_mark.index)
    return [(node.start_mark.index, node.end_mark.index, change.text),
            (line_end, line_end, f"  # {'.'.join(change.path[-2:]) if len(change.path) > 2 else change.path[-1]} {words}")]


def _node(root: yaml.Node, path: tuple[str, ...]) -> yaml.Node:
    node = root
    for part in path:
        child = _child(node, part)
        if child is None:
            raise KeyError(".".join(path))
        node = child
    return node


def _child(node: yaml.Node, key: str) -> Any:
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if k.value == key:
                return v
    if isinstance(node, yaml.SequenceNode) and key.isdigit():
        return node.value[int(key)]
    return None


def _key_column(node: yaml.MappingNode, key: str) -> int:
    return next(k.start_mark.column for k, _ in node.value if k.value == key)


def _line_end(text: str, index: int) -> int:
    end = text.find("\n", index)
    return len(text) if end < 0 else end


def _value(data: Any, path: tuple[str, ...]) -> Any:
    for part in path:
        data = data[part] if isinstance(data, dict) else data[int(part)]
    if isinstance(data, dict):
        return data.get("value")
    return data


def replace_reference(text: str, path: tuple[str, ...], new: str) -> str:
    """The string at ``path`` (a hierarchy's ``rulebases.ROLE``) replaced by ``new``."""
    node = _node(yaml.compose(text), path)
    if node.value == new:
        return text
    written = new if re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_./-]*", new) else json.dumps(new)
    return text[:node.start_mark.index] + written + text[node.end_mark.index:]
