"""Validate a located YAML document against a pydantic model, reporting by position.

pydantic says *what* is wrong by path; :class:`~fuzzyspec.source.Document` knows
*where* each path stands. This module joins the two, and rewrites pydantic's messages
into a user's words (an unknown key gets a "did you mean" from the model's own field
names). Any YAML-backed schema (rule files, world files) can use :func:`validate`.
"""

from __future__ import annotations

import types
import typing
from typing import Any, Hashable, TypeVar

from pydantic import BaseModel, ValidationError

from .conditions import HEDGE_WORDS
from .errors import Problem, SpecError, did_you_mean, one_of
from .source import Document

IDENTIFIER = r"^[A-Za-z_][A-Za-z0-9_]*$"  # the names of the rule-file language (spec.IDENTIFIER)
# A label in a condition, after any hedges ("not far", "very near"; spec.LabelText).
HEDGED_LABEL = rf"^\s*(({'|'.join(HEDGE_WORDS)})\s+)*[A-Za-z_][A-Za-z0-9_]*\s*$"

M = TypeVar("M", bound=BaseModel)


def validate(doc: Document, model: type[M], *, context: dict[str, Any] | None = None) -> M:
    """``model.model_validate(doc.data)``, with errors as ``file:line:column`` problems."""
    try:
        return model.model_validate(doc.data, context=context)
    except ValidationError as exc:
        raise SpecError(problems_from(exc, doc, model)) from None


def problems_from(exc: ValidationError, doc: Document, model: type[BaseModel], base: tuple = ()) -> list[Problem]:
    """Translate every pydantic error into a located :class:`Problem`."""
    problems: list[Problem] = []
    seen: set[tuple[Any, str]] = set()
    for error in _one_per_union(exc.errors(include_url=False), doc.data, base):
        names_key = error["type"] in ("missing", "extra_forbidden")
        path = data_path(doc.data, base + tuple(error["loc"]), names_key=names_key)
        message = _message(error, path, model, base)
        is_key = error["type"] == "extra_forbidden"
        problem = doc.problem(path, message, key=is_key)
        if (problem.location, problem.message) not in seen:
            seen.add((problem.location, problem.message))
            problems.append(problem)
    return problems


def _one_per_union(errors: list[dict[str, Any]], data: Any, base: tuple) -> list[dict[str, Any]]:
    """A value that fits no member of a union gets one error per member (``'not far'`` is
    neither a valid name nor a list); keep the member whose type matched, whose message
    says what is wrong with the value, and drop the "should be a list" noise."""
    by_place: dict[tuple, list[dict[str, Any]]] = {}
    for error in errors:
        by_place.setdefault(data_path(data, base + tuple(error["loc"])), []).append(error)
    kept = []
    for error in errors:
        here = by_place[data_path(data, base + tuple(error["loc"]))]
        wrong_type = error["type"].endswith("_type")
        if wrong_type and len(here) > 1 and any(not e["type"].endswith("_type") for e in here):
            continue
        kept.append(error)
    return kept


def data_path(data: Any, loc: tuple, *, names_key: bool = False) -> tuple[Hashable, ...]:
    """Keep the parts of a pydantic ``loc`` that exist in the data.

    pydantic puts union tags (``triangle``) and validator names into ``loc``; they are not
    keys of the document and would hide the true position.
    """
    path: list[Hashable] = []
    node = data
    for part in loc:
        if isinstance(node, dict) and part in node:
            path.append(part)
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            path.append(part)
            node = node[part]
        elif names_key and part == loc[-1] and isinstance(node, dict):
            path.append(part)  # a missing key: point at its parent mapping
            break
    return tuple(path)


def _message(error: dict[str, Any], path: tuple, model: type[BaseModel], base: tuple) -> str:
    kind, loc = error["type"], tuple(error["loc"])
    field = _field_name(path)
    if kind == "extra_forbidden":
        allowed = _allowed_keys(model, base + loc[:-1])
        hint = did_you_mean(str(loc[-1]), allowed) if allowed else ""
        known = f"; expected {one_of(allowed)}" if allowed and not hint else ""
        return f"unknown key '{loc[-1]}'{hint}{known}"
    if kind == "missing":
        return f"missing required key '{loc[-1]}'"
    if kind == "union_tag_invalid":
        ctx = error.get("ctx", {})
        tag, expected = ctx.get("tag"), ctx.get("expected_tags", "")
        return f"unknown {ctx.get('discriminator', 'tag').strip(chr(39))} '{tag}'{did_you_mean(str(tag), [t.strip(chr(39) + ' ') for t in expected.split(',')])}; expected {expected}"
    if kind == "union_tag_not_found":
        return f"missing required key {error.get('ctx', {}).get('discriminator', '')}"
    if kind == "too_long":
        most = error.get("ctx", {}).get("max_length")
        return f"{field}: more than {most} entries, the most allowed (docs/rule-files.md, Limits)"
    given = error.get("input")
    if kind in ("float_type", "int_type") and isinstance(given, str) and _reads_as_number(given):
        return f"{field}: a number written as a string ({given!r}); write it without quotes"
    if kind in ("float_type", "int_type") and isinstance(given, bool):
        return f"{field}: {str(given).lower()} is a boolean, not a number"
    if kind == "string_pattern_mismatch" and isinstance(given, str) and error.get("ctx", {}).get("pattern") == IDENTIFIER:
        return f"{field}: {_not_a_name(given)}"
    if kind == "string_pattern_mismatch" and isinstance(given, str) and error.get("ctx", {}).get("pattern") == HEDGED_LABEL:
        return f"{field}: {_not_a_label(given)}"
    text = error["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        text = text.removeprefix(prefix)
    if kind.startswith(("float", "int", "bool", "string", "literal", "finite", "greater", "less", "dict", "list")):
        return f"{field}: {text[0].lower() + text[1:]} (got {error.get('input')!r})"
    return f"{field}: {text}" if not text.startswith(field) else text


def _reads_as_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


_NAME_RULE = "a name is letters, digits and _, and does not start with a digit"


def _not_a_name(text: str) -> str:
    words = text.split()
    if len(words) > 1 and words[0].lower() in HEDGE_WORDS:
        return (f"'{text}' is not a name; hedges ({', '.join(HEDGE_WORDS)}) go before a label in a "
                "condition (if:, when:, given:), not here")
    return f"'{text}' is not a name ({_NAME_RULE})"


def _not_a_label(text: str) -> str:
    return f"'{text}' is not a name ({_NAME_RULE}; hedges may come before it: {', '.join(HEDGE_WORDS)})"


def _field_name(path: tuple) -> str:
    """``('world', 'equipment_walls', 2)`` → ``'item 3 of equipment_walls'``."""
    if not path:
        return "document"
    if isinstance(path[-1], int):
        owner = next((str(p) for p in reversed(path) if not isinstance(p, int)), "the list")
        return f"item {path[-1] + 1} of {owner}"
    return str(path[-1])


def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """The field names (by alias) of the model that stands at ``loc``, if one does."""
    target = _type_at(model, loc)
    if isinstance(target, type) and issubclass(target, BaseModel):
        return [f.alias or name for name, f in target.model_fields.items()]
    return []


def _type_at(tp: Any, loc: tuple) -> Any:
    for part in loc:
        tp = _unwrap(tp, part)
        if tp is None:
            return None
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            fields = {f.alias or n: f for n, f in tp.model_fields.items()}
            fields.update(tp.model_fields)
            if part in fields:
                tp = fields[part].annotation
                continue
            if _is_tag_of(tp, part):
                continue  # a union tag in the loc: the member is already chosen
            return None
        origin = typing.get_origin(tp)
        if origin in (dict, list, tuple):
            args = typing.get_args(tp)
            tp = args[-1] if origin is dict else args[0]
            continue
        return None
    return _unwrap(tp, None)


def _unwrap(tp: Any, part: Any) -> Any:
    """Strip Annotated/Optional and pick the union member a pydantic loc part names."""
    while True:
        origin = typing.get_origin(tp)
        if origin is typing.Annotated:
            tp = typing.get_args(tp)[0]
            continue
        if origin is typing.Union or origin is types.UnionType:
            members = [a for a in typing.get_args(tp) if a is not type(None)]
            models = [m for m in members if isinstance(m, type) and issubclass(m, BaseModel)]
            tagged = [m for m in models if _is_tag_of(m, part)]
            if tagged:
                return tagged[0]
            if len(members) == 1:
                tp = members[0]
                continue
            return models[0] if len(models) == 1 else None
        return tp


def _is_tag_of(model: type[BaseModel], part: Any) -> bool:
    for field in model.model_fields.values():
        if typing.get_origin(field.annotation) is typing.Literal and part in typing.get_args(field.annotation):
            return True
    return model.__name__ == part
