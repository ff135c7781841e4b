"""The text form of an antecedent: ``"service is poor or food is rancid"``.

A small recursive-descent parser (never ``eval``) for

    condition := conjunction ("or" conjunction)*
    conjunction := primary ("and" primary)*
    primary   := "(" condition ")" | VARIABLE "is" HEDGE* LABEL | VARIABLE "is" "any"
    HEDGE     := not | very | somewhat | extremely | seldom

``and`` binds tighter than ``or``, as in fuzzylite and in most languages. The result is a
tree of ("and" | "or", parts) tuples over :class:`Proposition` leaves; the names in it
are checked by the loader, which knows the inputs and their terms. Every error carries
the character offset where it was found, so the loader can point into the string.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Union

from .limits import MAX_CONDITION_DEPTH

HEDGE_WORDS = ("not", "very", "somewhat", "extremely", "seldom")
KEYWORDS = frozenset({"and", "or", "is", "any", *HEDGE_WORDS})
_TOKEN = re.compile(r"\s*(?:(?P<paren>[()])|(?P<word>[A-Za-z_][A-Za-z0-9_]*)|(?P<other>\S))")


class ConditionError(ValueError):
    def __init__(self, message: str, offset: int):
        super().__init__(message)
        self.message, self.offset = message, offset


@dataclass(frozen=True)
class Proposition:
    """``variable is hedges… label``; ``label`` None for ``variable is any``."""

    variable: str
    hedges: tuple[str, ...]
    label: str | None
    offset: int            # where the variable's name starts
    label_offset: int      # where the label (or 'any') starts


Tree = Union[Proposition, tuple]  # ("and" | "or", tuple[Tree, ...])


def parse_condition(text: str) -> Tree:
    tokens = _tokens(text)
    parser = _Parser(tokens, len(text))
    tree = parser.condition()
    if parser.position < len(tokens):
        kind, word, offset = tokens[parser.position]
        hint = " (join conditions with 'and' or 'or')" if kind == "word" else ""
        raise ConditionError(f"unexpected '{word}'{hint}", offset)
    return tree


def _tokens(text: str) -> list[tuple[str, str, int]]:
    tokens, position = [], 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if match is None:  # only trailing blanks are left
            break
        kind = match.lastgroup or ""
        start = match.start(kind)
        if kind == "other":
            raise ConditionError(f"'{match[kind]}' is not part of the condition language "
                                 "(write 'VARIABLE is LABEL', joined with 'and' / 'or')", start)
        tokens.append((kind, match[kind], start))
        position = match.end()
    return tokens


class _Parser:
    def __init__(self, tokens: list[tuple[str, str, int]], end: int):
        self.tokens, self.end, self.position = tokens, end, 0
        self.depth = 0  # brackets open: bounded, so Python's recursion limit is never reached

    def peek(self) -> str | None:
        return self.tokens[self.position][1] if self.position < len(self.tokens) else None

    def take(self, what: str) -> tuple[str, str, int]:
        if self.position >= len(self.tokens):
            raise ConditionError(f"the condition ends where {what} was expected", self.end)
        token = self.tokens[self.position]
        self.position += 1
        return token

    def condition(self) -> Tree:
        parts = [self.conjunction()]
        while self.peek() == "or":
            self.position += 1
            parts.append(self.conjunction())
        return parts[0] if len(parts) == 1 else ("or", tuple(parts))

    def conjunction(self) -> Tree:
        parts = [self.primary()]
        while self.peek() == "and":
            self.position += 1
            parts.append(self.primary())
        return parts[0] if len(parts) == 1 else ("and", tuple(parts))

    def primary(self) -> Tree:
        kind, word, offset = self.take("'VARIABLE is LABEL' or '('")
        if word == "(":
            self.depth += 1
            if self.depth > MAX_CONDITION_DEPTH:
                raise ConditionError(f"brackets nested more than {MAX_CONDITION_DEPTH} deep, the most a condition may nest "
                                     "(docs/rule-files.md, Limits)", offset)
            inner = self.condition()
            self.depth -= 1
            kind, closing, at = self.take("')'")
            if closing != ")":
                raise ConditionError(f"expected ')' but found '{closing}'", at)
            return inner
        if kind != "word" or word in KEYWORDS:
            raise ConditionError(f"expected an input name but found '{word}'", offset)
        _, is_word, at = self.take(f"'is' after '{word}'")
        if is_word != "is":
            raise ConditionError(f"expected 'is' after '{word}' but found '{is_word}'", at)
        hedges = []
        while self.peek() in HEDGE_WORDS:
            hedges.append(self.take("a label")[1])
        kind, label, at = self.take(f"a label of '{word}'")
        if kind != "word" or label in KEYWORDS - {"any"}:
            raise ConditionError(f"expected a label of '{word}' but found '{label}'", at)
        if label == "any":
            if hedges:
                raise ConditionError(f"'{' '.join(hedges)} any' means nothing: 'any' is always true", at)
            return Proposition(word, (), None, offset, at)
        return Proposition(word, tuple(hedges), label, offset, at)


def split_hedges(text: str) -> tuple[tuple[str, ...], str]:
    """``"not very poor"`` → (("not", "very"), "poor"): a label as written in the mapping form."""
    words = text.split()
    return tuple(words[:-1]), words[-1]
