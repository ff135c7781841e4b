"""Membership-function shapes ("terms") of the rule-file language.

Each shape is a small pydantic model with named parameters, an order check, a
vectorised ``membership`` (numpy in, numpy out) and a one-line text form that
round-trips: ``term_from_text(term.text()) == term``. Parameters may be written as
numbers or as names of the file's constants; names are resolved while validating
(the loader passes the constants in the validation context).
"""

from __future__ import annotations

import math
from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationInfo, model_validator

from .errors import did_you_mean


def _resolve_constant(value: Any, info: ValidationInfo) -> Any:
    """Replace a constant's name by its value (the loader supplies the constants)."""
    if isinstance(value, str) and not _looks_numeric(value):
        constants = (info.context or {}).get("constants", {})
        text = value.strip()
        sign, name = (-1.0, text[1:].strip()) if text.startswith("-") else (1.0, text.lstrip("+").strip())
        if name in constants:
            return sign * constants[name]
        raise ValueError(f"unknown constant '{name}'{did_you_mean(name, constants)}")
    return value


def looks_numeric(text: str) -> bool:
    """Whether ``text`` reads as a number: such a string is refused where a number goes."""
    return _looks_numeric(text)


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _rise(x: np.ndarray, a: float, b: float) -> np.ndarray:
    """0 up to a, linear to 1 at b, 1 after (a vertical step when a == b)."""
    if b > a:
        return np.clip((x - a) / (b - a), 0.0, 1.0)
    return (x >= a).astype(float)


def _fall(x: np.ndarray, c: float, d: float) -> np.ndarray:
    """1 up to c, linear to 0 at d, 0 after (a vertical step when c == d)."""
    if d > c:
        return np.clip((d - x) / (d - c), 0.0, 1.0)
    return (x <= d).astype(float)


def _rise1(x: float, a: float, b: float) -> float:
    """Scalar twin of :func:`_rise` (same arithmetic, no numpy call overhead)."""
    if b > a:
        return min(max((x - a) / (b - a), 0.0), 1.0)
    return 1.0 if x >= a else 0.0


def _fall1(x: float, c: float, d: float) -> float:
    if d > c:
        return min(max((d - x) / (d - c), 0.0), 1.0)
    return 1.0 if x <= d else 0.0


def _fmt(value: float) -> str:
    return repr(float(value)).removesuffix(".0") if float(value).is_integer() else repr(float(value))


class Term(BaseModel):
    """Base of every shape: frozen, no unknown keys, finite parameters."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, strict=True)
    shape: str
    parameter_names: ClassVar[tuple[str, ...]] = ()
    # Whether the shape stays non-zero for ever to the left / to the right. On a circular
    # input such a side ends at the range edge instead of wrapping round (a shoulder
    # that wrapped would cover the whole circle).
    open_ended: ClassVar[tuple[bool, bool]] = (False, False)

    @model_validator(mode="before")
    @classmethod
    def _constants(cls, data: Any, info: ValidationInfo) -> Any:
        if isinstance(data, dict):
            return {k: (v if k == "shape" else _resolve_constant(v, info)) for k, v in data.items()}
        return data

    def membership(self, x: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def mu(self, x: float) -> float:
        """Membership of one float: the scalar twin of :meth:`membership`."""
        return float(self.membership(np.asarray(x)))

    def parameters(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in self.parameter_names}

    def text(self) -> str:
        """The one-line text form, e.g. ``triangle(a=-15, b=0, c=15)``."""
        args = ", ".join(f"{k}={_fmt(v)}" for k, v in self.parameters().items())
        return f"{self.shape}({args})"

    def breakpoints(self) -> list[tuple[float, float]] | None:
        """(x, μ) corners of a piecewise-linear shape, or None for curved shapes.

        Outside the first and last corner the membership stays at the end value.
        """
        return None

    def support(self) -> tuple[float, float]:
        """An interval outside which membership is 0 (may be infinite)."""
        return (-math.inf, math.inf)

    def peak(self) -> float:
        """A point of maximal membership (used for crisp centres and labels)."""
        raise NotImplementedError  # pragma: no cover - every shape overrides


def _ordered(names: tuple[str, ...], values: tuple[float, ...]) -> None:
    for (n1, v1), (n2, v2) in zip(zip(names, values), zip(names[1:], values[1:])):
        if v1 > v2:
            chain = " ≤ ".join(names)
            raise ValueError(f"parameters must satisfy {chain}, but {n1}={_fmt(v1)} > {n2}={_fmt(v2)}")


class Triangle(Term):
    shape: Literal["triangle"] = "triangle"
    a: float
    b: float
    c: float
    parameter_names: ClassVar[tuple[str, ...]] = ("a", "b", "c")

    @model_validator(mode="after")
    def _order(self) -> "Triangle":
        _ordered(self.parameter_names, (self.a, self.b, self.c))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return np.minimum(_rise(x, self.a, self.b), _fall(x, self.b, self.c))

    def mu(self, x: float) -> float:
        return min(_rise1(x, self.a, self.b), _fall1(x, self.b, self.c))

    def breakpoints(self) -> list[tuple[float, float]]:
        return [(self.a, 0.0), (self.b, 1.0), (self.c, 0.0)]

    def support(self) -> tuple[float, float]:
        return (self.a, self.c)

    def peak(self) -> float:
        return self.b


class Trapezoid(Term):
    shape: Literal["trapezoid"] = "trapezoid"
    a: float
    b: float
    c: float
    d: float
    parameter_names: ClassVar[tuple[str, ...]] = ("a", "b", "c", "d")

    @model_validator(mode="after")
    def _order(self) -> "Trapezoid":
        _ordered(self.parameter_names, (self.a, self.b, self.c, self.d))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return np.minimum(_rise(x, self.a, self.b), _fall(x, self.c, self.d))

    def mu(self, x: float) -> float:
        return min(_rise1(x, self.a, self.b), _fall1(x, self.c, self.d))

    def breakpoints(self) -> list[tuple[float, float]]:
        return [(self.a, 0.0), (self.b, 1.0), (self.c, 1.0), (self.d, 0.0)]

    def support(self) -> tuple[float, float]:
        return (self.a, self.d)

    def peak(self) -> float:
        return 0.5 * (self.b + self.c)


class LeftShoulder(Term):
    """Full membership to the left of ``a``, falling to 0 at ``b``."""

    shape: Literal["left_shoulder"] = "left_shoulder"
    a: float
    b: float
    parameter_names: ClassVar[tuple[str, ...]] = ("a", "b")
    open_ended: ClassVar[tuple[bool, bool]] = (True, False)

    @model_validator(mode="after")
    def _order(self) -> "LeftShoulder":
        _ordered(self.parameter_names, (self.a, self.b))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _fall(x, self.a, self.b)

    def mu(self, x: float) -> float:
        return _fall1(x, self.a, self.b)

    def breakpoints(self) -> list[tuple[float, float]]:
        return [(self.a, 1.0), (self.b, 0.0)]

    def support(self) -> tuple[float, float]:
        return (-math.inf, self.b)

    def peak(self) -> float:
        return self.a


class RightShoulder(Term):
    """Zero membership to the left of ``a``, rising to 1 at ``b`` and staying there."""

    shape: Literal["right_shoulder"] = "right_shoulder"
    a: float
    b: float
    parameter_names: ClassVar[tuple[str, ...]] = ("a", "b")
    open_ended: ClassVar[tuple[bool, bool]] = (False, True)

    @model_validator(mode="after")
    def _order(self) -> "RightShoulder":
        _ordered(self.parameter_names, (self.a, self.b))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _rise(x, self.a, self.b)

    def mu(self, x: float) -> float:
        return _rise1(x, self.a, self.b)

    def breakpoints(self) -> list[tuple[float, float]]:
        return [(self.a, 0.0), (self.b, 1.0)]

    def support(self) -> tuple[float, float]:
        return (self.a, math.inf)

    def peak(self) -> float:
        return self.b


class Gaussian(Term):
    shape: Literal["gaussian"] = "gaussian"
    mean: float
    sigma: float
    parameter_names: ClassVar[tuple[str, ...]] = ("mean", "sigma")

    @model_validator(mode="after")
    def _positive(self) -> "Gaussian":
        if self.sigma <= 0:
            raise ValueError(f"sigma must be > 0, got {_fmt(self.sigma)}")
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return np.exp(-0.5 * ((x - self.mean) / self.sigma) ** 2)

    def mu(self, x: float) -> float:
        z = (x - self.mean) / self.sigma
        return math.exp(-0.5 * (z * z))  # z * z: inf past 1e154, where ** raises OverflowError

    def peak(self) -> float:
        return self.mean


class Singleton(Term):
    """Membership 1 at exactly one point (a crisp value, or a Mamdani output spike)."""

    shape: Literal["singleton"] = "singleton"
    at: float
    parameter_names: ClassVar[tuple[str, ...]] = ("at",)

    def membership(self, x: np.ndarray) -> np.ndarray:
        return (x == self.at).astype(float)

    def mu(self, x: float) -> float:
        return 1.0 if x == self.at else 0.0

    def support(self) -> tuple[float, float]:
        return (self.at, self.at)

    def peak(self) -> float:
        return self.at


class Constant(Term):
    """The same membership everywhere: a term that is always (partly) true."""

    shape: Literal["constant"] = "constant"
    level: float
    parameter_names: ClassVar[tuple[str, ...]] = ("level",)
    open_ended: ClassVar[tuple[bool, bool]] = (True, True)

    @model_validator(mode="after")
    def _unit_interval(self) -> "Constant":
        if not 0.0 <= self.level <= 1.0:
            raise ValueError(f"level must be in [0, 1], got {_fmt(self.level)}")
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return np.full(np.shape(x), self.level, dtype=float)

    def mu(self, x: float) -> float:
        return self.level

    def peak(self) -> float:
        return 0.0


class Power(Term):
    """((x − zero)/(one − zero))^exponent clipped to [0, 1]; the paper's μ(I) = I²."""

    shape: Literal["power"] = "power"
    zero: float = 0.0
    one: float = 1.0
    exponent: float
    parameter_names: ClassVar[tuple[str, ...]] = ("zero", "one", "exponent")
    open_ended: ClassVar[tuple[bool, bool]] = (False, True)

    @model_validator(mode="after")
    def _valid(self) -> "Power":
        if not self.zero < self.one:
            raise ValueError(f"parameters must satisfy zero < one, but zero={_fmt(self.zero)}, one={_fmt(self.one)}")
        if self.exponent <= 0:
            raise ValueError(f"exponent must be > 0, got {_fmt(self.exponent)}")
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return power_array(np.clip((x - self.zero) / (self.one - self.zero), 0.0, 1.0), self.exponent)

    def mu(self, x: float) -> float:
        return power_float(min(max((x - self.zero) / (self.one - self.zero), 0.0), 1.0), self.exponent)

    def breakpoints(self) -> list[tuple[float, float]] | None:
        if self.exponent == 1.0:
            return [(self.zero, 0.0), (self.one, 1.0)]
        return None

    def support(self) -> tuple[float, float]:
        return (self.zero, math.inf)

    def peak(self) -> float:
        return self.one


def power_array(r: np.ndarray, exponent: float) -> np.ndarray:
    """r ** exponent over an array, rounded as :func:`power_float` rounds it."""
    return np.square(r) if exponent == 2.0 else np.power(r, exponent)


def power_float(r: float, exponent: float) -> float:
    """r ** exponent for one float with numpy's rounding: the C library's pow (behind
    Python's ``**``) differs from numpy's in the last bit, even for the square, which
    numpy computes as r·r. Same bits on the scalar and the batch paths."""
    return r * r if exponent == 2.0 else float(np.power(r, exponent))


# The shapes of this module; fuzzyspec.term_catalog joins them with the curved ones.
STRAIGHT_SHAPES: tuple[type[Term], ...] = (Triangle, Trapezoid, LeftShoulder, RightShoulder, Gaussian, Singleton, Constant, Power)
