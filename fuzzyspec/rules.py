"""Rules as the engine sees them: the list form and the table form both end here."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

from .errors import Location
from .expressions import BoundExpression

# T-S consequents are expressions; Mamdani consequents name an output term.
Consequent = Union[BoundExpression, str]


@dataclass(frozen=True)
class Clause:
    """``input is label`` — or, with several labels, ``input is (A or B)``."""

    input: str
    labels: tuple[str, ...]

    def text(self) -> str:
        if len(self.labels) == 1:
            return f"{self.input} is {self.labels[0]}"
        return f"{self.input} is ({' or '.join(self.labels)})"


@dataclass(frozen=True)
class Rule:
    clauses: tuple[Clause, ...]
    consequents: dict[str, Consequent]
    weight: float = 1.0
    origin: str = ""
    location: Location | None = field(default=None, compare=False)

    def text(self) -> str:
        condition = " and ".join(c.text() for c in self.clauses) or "always"
        actions = ", ".join(
            f"{name} is {value}" if isinstance(value, str) else f"{name} = {value.text()}"
            for name, value in self.consequents.items()
        )
        weight = f" with {self.weight:g}" if self.weight != 1.0 else ""
        return f"if {condition} then {actions}{weight}"
