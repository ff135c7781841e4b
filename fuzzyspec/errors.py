"""Errors that point at the place in a file where the user wrote something wrong.

Every problem found while loading a rule file (or any YAML document read through
:mod:`fuzzyspec.source`) is reported as ``file:line:column: what is wrong``, so that an
editor can jump to it and a user never has to read a traceback or a pydantic dump.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Iterable, Sequence


@dataclass(frozen=True)
class Location:
    """A place in a source file; ``line`` and ``column`` count from 1."""

    file: str
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        if self.line is None:
            return self.file
        if self.column is None:
            return f"{self.file}:{self.line}"
        return f"{self.file}:{self.line}:{self.column}"


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input, and where it is."""

    location: Location
    message: str

    def __str__(self) -> str:
        return f"{self.location}: {self.message}"


class SpecError(Exception):
    """One or more problems in a user's file, each with its location.

    ``str(error)`` is the list of ``file:line:column: message`` lines, ready to print.
    """

    def __init__(self, problems: Sequence[Problem]):
        if not problems:
            raise ValueError("SpecError needs at least one problem")
        self.problems: tuple[Problem, ...] = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    @classmethod
    def at(cls, location: Location, message: str) -> "SpecError":
        return cls([Problem(location, message)])


class EvaluationError(ValueError):
    """Bad input at evaluation time: NaN, out of range under ``error``, no rule fired."""


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """A ``" (did you mean 'x'?)"`` suffix when a close match exists, else ``""``."""
    matches = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return f" (did you mean '{matches[0]}'?)" if matches else ""


def one_of(choices: Iterable[str]) -> str:
    """``"one of 'a', 'b', 'c'"`` for an error message."""
    return "one of " + ", ".join(f"'{c}'" for c in choices)
