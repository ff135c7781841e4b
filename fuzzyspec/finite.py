"""Every number that reaches an output is finite, or the evaluation stops naming why.

NaN is how the fast paths mark "no rule fired" (the file's choice is applied then), so
a NaN or infinity from anywhere else must never travel that far. The checks here run
on the rare path only: a batch is tested with one ``isfinite`` over values that are
already computed, and the rules are searched only when something is wrong.

The rule: a rule that does not fire (strength 0) contributes nothing, even where its
consequent cannot be computed (``1 / x`` at x = 0); a rule that fires with a consequent
that is not a finite number is an error naming the rule, as is a NaN firing strength
(a membership function evaluated beyond what doubles hold) and an output whose
weighted sum overflows.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .errors import EvaluationError


class NotFinite(EvaluationError):
    """What is not finite; ``column`` is the point of a batch (None for one point).

    The evaluator that caught it adds the source file and the input values."""

    def __init__(self, what: str, column: int | None = None):
        super().__init__(what)
        self.what, self.column = what, column

    def shifted(self, offset: int) -> "NotFinite":
        """The same problem, its column counted from ``offset`` earlier (chunked batches)."""
        return NotFinite(self.what, None if self.column is None else self.column + offset)


def rule_label(origin: str, location: object) -> str:
    return f"rule {origin} ({location})"


def consequent_problem(label: str, output: str, value: float, column: int | None = None) -> NotFinite:
    return NotFinite(f"{label} fires and gives '{output}' = {value} (not a finite number)", column)


def strength_problem(label: str, column: int | None = None) -> NotFinite:
    return NotFinite(f"{label} has a firing strength of NaN (a membership degree that doubles cannot hold)", column)


def overflow_problem(output: str, column: int | None = None) -> NotFinite:
    return NotFinite(f"output '{output}' is not a finite number: the weighted sum of its rules' consequents overflows", column)


def empty_set_problem(output: str, column: int | None = None) -> NotFinite:
    return NotFinite(f"output '{output}': rules fired, but the set they conclude is zero at every sampled point "
                     "(a term narrower than the grid step, or outside the range): raise the resolution or widen the term",
                     column)


def finite_consequents(c: np.ndarray, w: np.ndarray, rule_of: np.ndarray, labels: Sequence[str], output: str) -> np.ndarray:
    """``c`` (rules × 1 or × B) with every entry finite: where a rule does not fire (w = 0)
    a value that is not finite becomes 0; where it fires, :class:`NotFinite` names it.
    ``rule_of`` gives the rule index of each row (rules × 1) or entry (rules × B)."""
    bad = ~np.isfinite(c)
    if not bad.any():
        return c
    firing = bad & ~(w == 0.0)
    if firing.any():
        row, column = (int(i[0]) for i in np.nonzero(firing))
        rule = int(np.broadcast_to(rule_of, firing.shape)[row, column])
        value = float(np.broadcast_to(c, firing.shape)[row, column])
        raise consequent_problem(labels[rule], output, value, column)
    return np.where(bad, 0.0, np.broadcast_to(c, np.broadcast_shapes(c.shape, w.shape)))


def check_outputs(value: np.ndarray, total: np.ndarray, output: str, w: np.ndarray, rule_of: np.ndarray,
                  labels: Sequence[str]) -> None:
    """Refuse a NaN total strength (naming the first rule whose strength is NaN) and a value
    that is not finite where some rule fired (an overflow)."""
    nan_total = np.isnan(total)
    if nan_total.any():
        column = int(np.nonzero(nan_total)[0][0])
        row = int(np.nonzero(np.isnan(w[:, column]))[0][0]) if np.isnan(w[:, column]).any() else 0
        raise strength_problem(labels[int(np.broadcast_to(rule_of, w.shape)[row, column])], column)
    bad = (total > 0.0) & ~np.isfinite(value)
    if bad.any():
        raise overflow_problem(output, int(np.nonzero(bad)[0][0]))
