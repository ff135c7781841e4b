"""Orderings a tune keeps: the ones the term definitions need, and the repair of a candidate.

A triangle needs a ≤ b ≤ c, a trapezoid a ≤ b ≤ c ≤ d, a shoulder a ≤ b, a power
zero < one: a candidate that breaks one does not load. Each is written as
``lower + gap ≤ upper`` between two affine forms of the parameter vector (a tuned
breakpoint, a signed tuned constant, or a fixed number), derived wherever a tuned
parameter appears in a term. ``keep_term_order`` adds that the tops of an input's terms
keep the order they start in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np

if TYPE_CHECKING:
    from .parameters import LoadedFiles, ParameterSpace

# The parameters of a shape that must not decrease, in order (fuzzyspec/terms.py checks them).
ORDERED_PARAMETERS: dict[str, tuple[str, ...]] = {
    "triangle": ("a", "b", "c"), "trapezoid": ("a", "b", "c", "d"),
    "left_shoulder": ("a", "b"), "right_shoulder": ("a", "b"), "power": ("zero", "one"),
}
STRICT_SHAPES = {"power"}            # zero < one, not ≤
STRICT_GAP = 1e-9
# The parameter that places a term's top, for keep_term_order.
TOP_PARAMETER = {"triangle": "b", "trapezoid": "b", "left_shoulder": "a", "right_shoulder": "b",
                 "singleton": "at", "gaussian": "mean"}
REPAIR_SWEEPS = 200


@dataclass(frozen=True)
class Affine:
    """coef · x[index] + offset (index None: a fixed number)."""

    index: int | None
    coef: float = 1.0
    offset: float = 0.0

    def value(self, x: np.ndarray) -> float:
        return self.offset + (self.coef * float(x[self.index]) if self.index is not None else 0.0)


@dataclass(frozen=True)
class Constraint:
    lower: Affine
    upper: Affine
    gap: float          # lower + gap ≤ upper
    reason: str         # "navigation.delta_theta.M: a ≤ b"

    def violation(self, x: np.ndarray) -> float:
        return max(0.0, self.lower.value(x) + self.gap - self.upper.value(x))


def meet(c: Constraint, y: np.ndarray) -> None:
    lo, hi = c.lower, c.upper
    excess = lo.value(y) + c.gap - hi.value(y)
    if lo.index is not None and hi.index is not None and lo.index != hi.index:
        y[lo.index] -= excess / 2 / lo.coef
        y[hi.index] += excess / 2 / hi.coef
    elif lo.index is not None:
        y[lo.index] -= excess / lo.coef
    elif hi.index is not None:
        y[hi.index] += excess / hi.coef


def derived_constraints(space: ParameterSpace, files: LoadedFiles, *, keep_term_order: bool) -> list[Constraint]:
    """The orderings every tuned term needs (and, with ``keep_term_order``, its neighbours' order)."""
    index = {(p.role, p.path): k for k, p in enumerate(space.parameters)}
    out: list[Constraint] = []
    for role, doc in files.rule_files.items():
        if not any(p.role == role for p in space.parameters):
            continue
        data = doc.data
        constants = {name: _number(c) for name, c in (data.get("constants") or {}).items()}
        for section in ("inputs", "outputs"):
            for variable, spec in (data.get(section) or {}).items():
                terms = (spec or {}).get("terms") or {}
                tops: list[tuple[float, Affine, str]] = []
                for term, written in terms.items():
                    if not isinstance(written, dict):
                        continue
                    shape = written.get("shape")

                    def form(parameter: str) -> Affine | None:
                        return _affine(written.get(parameter), role, (section, variable, "terms", term, parameter),
                                       index, constants)

                    label = f"{role + '.' if role else ''}{variable}.{term}"
                    names = ORDERED_PARAMETERS.get(shape, ())
                    for a, b in zip(names, names[1:]):
                        lo, hi = form(a), form(b)
                        if lo is not None and hi is not None and (lo.index is not None or hi.index is not None):
                            gap = STRICT_GAP if shape in STRICT_SHAPES else 0.0
                            out.append(Constraint(lo, hi, gap, f"{label}: {a} ≤ {b}"))
                    top = TOP_PARAMETER.get(shape)
                    if top is not None and (aff := form(top)) is not None:
                        tops.append((aff.value(space.start), aff, f"{label}.{top}"))
                if keep_term_order:
                    tops.sort(key=lambda t: t[0])
                    for (_, lo, a), (_, hi, b) in zip(tops, tops[1:]):
                        if lo.index is not None or hi.index is not None:
                            out.append(Constraint(lo, hi, 0.0, f"term order: {a} ≤ {b}"))
    return out


def _affine(value: Any, role: str, path: tuple, index: Mapping, constants: Mapping[str, float | None]) -> Affine | None:
    """A term parameter as coef · x[k] + offset: a tuned breakpoint, a (signed) tuned constant, or a number."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        k = index.get((role, path))
        return Affine(k) if k is not None else Affine(None, offset=float(value))
    if isinstance(value, str):
        text = value.strip()
        sign, name = (-1.0, text[1:].strip()) if text.startswith("-") else (1.0, text.lstrip("+").strip())
        k = index.get((role, ("constants", name)))
        if k is not None:
            return Affine(k, coef=sign)
        fixed = constants.get(name)
        return Affine(None, offset=sign * fixed) if fixed is not None else None
    return None



def _number(written: Any) -> float | None:
    value = written.get("value") if isinstance(written, dict) else written
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)
