"""The curved membership shapes of MATLAB's Fuzzy Logic Toolbox and fuzzylite.

Each class states its formula exactly (the C code generator and the interop mappings
rely on it); ``membership`` (numpy) and ``mu`` (one float) compute the same formula.
All of them are smooth or piecewise-quadratic, so :meth:`~fuzzyspec.terms.Term.breakpoints`
is None: a Mamdani output using one cannot take the exact centroid (the loader says so).

Notation: σ(s, c; x) = 1 / (1 + exp(−s·(x − c))), the logistic sigmoid of slope ``s``
crossing 1/2 at ``c``.
"""

from __future__ import annotations

import math
from typing import ClassVar, Literal

import numpy as np
from pydantic import model_validator

from .terms import Term, _fmt, _ordered


def _sigmoid(x: np.ndarray, slope: float, center: float) -> np.ndarray:
    # exp overflows to inf far on the zero side, and 1/(1 + inf) is the correct 0.
    with np.errstate(over="ignore"):
        return 1.0 / (1.0 + np.exp(-slope * (x - center)))


def _sigmoid1(x: float, slope: float, center: float) -> float:
    z = -slope * (x - center)
    return 0.0 if z > 709.0 else 1.0 / (1.0 + math.exp(z))


def _gaussian1(z: float) -> float:
    return math.exp(-0.5 * (z * z))  # z * z: inf past 1e154, where ** raises OverflowError


def _positive(**values: float) -> None:
    for name, value in values.items():
        if not value > 0:
            raise ValueError(f"{name} must be > 0, got {_fmt(value)}")


def _nonzero(**values: float) -> None:
    for name, value in values.items():
        if value == 0:
            raise ValueError(f"{name} must not be 0 (a flat sigmoid is the constant 1/2; use 'constant')")


class Sigmoid(Term):
    """μ(x) = σ(slope, inflection; x) = 1 / (1 + exp(−slope·(x − inflection))).

    Rises to 1 for slope > 0, falls for slope < 0. fuzzylite ``Sigmoid inflection slope``;
    MATLAB ``sigmf [slope inflection]``.
    """

    shape: Literal["sigmoid"] = "sigmoid"
    inflection: float
    slope: float
    parameter_names: ClassVar[tuple[str, ...]] = ("inflection", "slope")

    @model_validator(mode="after")
    def _valid(self) -> "Sigmoid":
        _nonzero(slope=self.slope)
        return self

    @property
    def open_ended(self) -> tuple[bool, bool]:  # type: ignore[override]
        return (self.slope < 0, self.slope > 0)

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _sigmoid(x, self.slope, self.inflection)

    def mu(self, x: float) -> float:
        return _sigmoid1(x, self.slope, self.inflection)

    def peak(self) -> float:
        # μ ≥ 0.982 four "slope lengths" past the inflection: the crisp centre on that side.
        return self.inflection + 4.0 / self.slope


class SigmoidDifference(Term):
    """μ(x) = |σ(rising, left; x) − σ(falling, right; x)|.

    With left < right and both slopes positive this is a smooth plateau between ``left``
    and ``right``. fuzzylite ``SigmoidDifference left rising falling right``; MATLAB
    ``dsigmf [rising left falling right]`` (MATLAB writes f₁ − f₂ without the absolute
    value: the two agree wherever f₁ ≥ f₂, which holds for left ≤ right, rising ≥ falling > 0).
    """

    shape: Literal["sigmoid_difference"] = "sigmoid_difference"
    left: float
    rising: float
    falling: float
    right: float
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "rising", "falling", "right")

    @model_validator(mode="after")
    def _valid(self) -> "SigmoidDifference":
        _nonzero(rising=self.rising, falling=self.falling)
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return np.abs(_sigmoid(x, self.rising, self.left) - _sigmoid(x, self.falling, self.right))

    def mu(self, x: float) -> float:
        return abs(_sigmoid1(x, self.rising, self.left) - _sigmoid1(x, self.falling, self.right))

    def peak(self) -> float:
        return 0.5 * (self.left + self.right)


class SigmoidProduct(Term):
    """μ(x) = σ(rising, left; x) · σ(falling, right; x).

    A plateau between ``left`` and ``right`` for rising > 0 > falling. fuzzylite
    ``SigmoidProduct left rising falling right``; MATLAB ``psigmf [rising left falling right]``.
    """

    shape: Literal["sigmoid_product"] = "sigmoid_product"
    left: float
    rising: float
    falling: float
    right: float
    parameter_names: ClassVar[tuple[str, ...]] = ("left", "rising", "falling", "right")

    @model_validator(mode="after")
    def _valid(self) -> "SigmoidProduct":
        _nonzero(rising=self.rising, falling=self.falling)
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _sigmoid(x, self.rising, self.left) * _sigmoid(x, self.falling, self.right)

    def mu(self, x: float) -> float:
        return _sigmoid1(x, self.rising, self.left) * _sigmoid1(x, self.falling, self.right)

    def peak(self) -> float:
        return 0.5 * (self.left + self.right)


class Bell(Term):
    """Generalised bell: μ(x) = 1 / (1 + |(x − center) / width|^(2·slope)).

    μ = 1/2 at center ± width; ``slope`` sets how steep the sides are. fuzzylite
    ``Bell center width slope``; MATLAB ``gbellmf [width slope center]``.
    """

    shape: Literal["bell"] = "bell"
    center: float
    width: float
    slope: float
    parameter_names: ClassVar[tuple[str, ...]] = ("center", "width", "slope")

    @model_validator(mode="after")
    def _valid(self) -> "Bell":
        _positive(width=self.width, slope=self.slope)
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        with np.errstate(over="ignore"):
            return 1.0 / (1.0 + np.power(np.abs((x - self.center) / self.width), 2.0 * self.slope))

    def mu(self, x: float) -> float:
        try:
            return 1.0 / (1.0 + abs((x - self.center) / self.width) ** (2.0 * self.slope))
        except OverflowError:
            return 0.0

    def peak(self) -> float:
        return self.center


def _s_shape(x: np.ndarray, start: float, end: float) -> np.ndarray:
    r = (x - start) / (end - start)
    q = (x - end) / (end - start)
    return np.where(x <= start, 0.0, np.where(x <= 0.5 * (start + end), 2.0 * r * r,
                                              np.where(x < end, 1.0 - 2.0 * q * q, 1.0)))


def _s_shape1(x: float, start: float, end: float) -> float:
    if x <= start:
        return 0.0
    if x <= 0.5 * (start + end):
        r = (x - start) / (end - start)
        return 2.0 * r * r
    if x < end:
        q = (x - end) / (end - start)
        return 1.0 - 2.0 * q * q
    return 1.0


class SShape(Term):
    """The spline-based S curve from 0 at ``start`` to 1 at ``end`` (start < end):

    μ = 0 for x ≤ start; 2·((x − start)/(end − start))² for x ≤ (start + end)/2;
    1 − 2·((x − end)/(end − start))² for x < end; 1 for x ≥ end.
    fuzzylite ``SShape start end``; MATLAB ``smf [start end]``.
    """

    shape: Literal["s_shape"] = "s_shape"
    start: float
    end: float
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")
    open_ended: ClassVar[tuple[bool, bool]] = (False, True)

    @model_validator(mode="after")
    def _order(self) -> "SShape":
        _strictly_ordered(self.parameter_names, (self.start, self.end))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _s_shape(x, self.start, self.end)

    def mu(self, x: float) -> float:
        return _s_shape1(x, self.start, self.end)

    def support(self) -> tuple[float, float]:
        return (self.start, math.inf)

    def peak(self) -> float:
        return self.end


class ZShape(Term):
    """The mirror of :class:`SShape`: 1 up to ``start``, 0 from ``end`` (start < end):

    μ = 1 − S(x; start, end), i.e. 1 for x ≤ start; 1 − 2·((x − start)/(end − start))²
    up to the midpoint; 2·((x − end)/(end − start))² for x < end; 0 after.
    fuzzylite ``ZShape start end``; MATLAB ``zmf [start end]``.
    """

    shape: Literal["z_shape"] = "z_shape"
    start: float
    end: float
    parameter_names: ClassVar[tuple[str, ...]] = ("start", "end")
    open_ended: ClassVar[tuple[bool, bool]] = (True, False)

    @model_validator(mode="after")
    def _order(self) -> "ZShape":
        _strictly_ordered(self.parameter_names, (self.start, self.end))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return 1.0 - _s_shape(x, self.start, self.end)

    def mu(self, x: float) -> float:
        return 1.0 - _s_shape1(x, self.start, self.end)

    def support(self) -> tuple[float, float]:
        return (-math.inf, self.end)

    def peak(self) -> float:
        return self.start


class PiShape(Term):
    """μ(x) = S(x; bottom_left, top_left) · Z(x; top_right, bottom_right): an S rise, a
    plateau at 1 from top_left to top_right, a Z fall (bottom_left < top_left ≤ top_right <
    bottom_right). fuzzylite ``PiShape bl tl tr br``; MATLAB ``pimf [bl tl tr br]``.
    """

    shape: Literal["pi_shape"] = "pi_shape"
    bottom_left: float
    top_left: float
    top_right: float
    bottom_right: float
    parameter_names: ClassVar[tuple[str, ...]] = ("bottom_left", "top_left", "top_right", "bottom_right")

    @model_validator(mode="after")
    def _order(self) -> "PiShape":
        _ordered(self.parameter_names, (self.bottom_left, self.top_left, self.top_right, self.bottom_right))
        _strictly_ordered(("bottom_left", "top_left"), (self.bottom_left, self.top_left))
        _strictly_ordered(("top_right", "bottom_right"), (self.top_right, self.bottom_right))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        return _s_shape(x, self.bottom_left, self.top_left) * (1.0 - _s_shape(x, self.top_right, self.bottom_right))

    def mu(self, x: float) -> float:
        return _s_shape1(x, self.bottom_left, self.top_left) * (1.0 - _s_shape1(x, self.top_right, self.bottom_right))

    def support(self) -> tuple[float, float]:
        return (self.bottom_left, self.bottom_right)

    def peak(self) -> float:
        return 0.5 * (self.top_left + self.top_right)


class TwoSidedGaussian(Term):
    """A Gaussian left side, a plateau, a Gaussian right side (left_mean ≤ right_mean):

    μ(x) = g_L(x) · g_R(x) with g_L = exp(−(x − left_mean)² / (2·left_sigma²)) for
    x < left_mean, else 1, and g_R = exp(−(x − right_mean)² / (2·right_sigma²)) for
    x > right_mean, else 1. fuzzylite ``GaussianProduct left_mean left_sigma right_mean
    right_sigma``; MATLAB ``gauss2mf [left_sigma left_mean right_sigma right_mean]``.
    """

    shape: Literal["two_sided_gaussian"] = "two_sided_gaussian"
    left_mean: float
    left_sigma: float
    right_mean: float
    right_sigma: float
    parameter_names: ClassVar[tuple[str, ...]] = ("left_mean", "left_sigma", "right_mean", "right_sigma")

    @model_validator(mode="after")
    def _valid(self) -> "TwoSidedGaussian":
        _positive(left_sigma=self.left_sigma, right_sigma=self.right_sigma)
        _ordered(("left_mean", "right_mean"), (self.left_mean, self.right_mean))
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        left = np.where(x < self.left_mean, np.exp(-0.5 * ((x - self.left_mean) / self.left_sigma) ** 2), 1.0)
        right = np.where(x > self.right_mean, np.exp(-0.5 * ((x - self.right_mean) / self.right_sigma) ** 2), 1.0)
        return left * right

    def mu(self, x: float) -> float:
        left = _gaussian1((x - self.left_mean) / self.left_sigma) if x < self.left_mean else 1.0
        right = _gaussian1((x - self.right_mean) / self.right_sigma) if x > self.right_mean else 1.0
        return left * right

    def peak(self) -> float:
        return 0.5 * (self.left_mean + self.right_mean)


class Cosine(Term):
    """μ(x) = (1 + cos(2π·(x − center)/width)) / 2 for |x − center| ≤ width/2, else 0.

    A raised cosine, 1 at ``center`` and 0 at center ± width/2 (width > 0).
    fuzzylite ``Cosine center width``; MATLAB has no counterpart.
    """

    shape: Literal["cosine"] = "cosine"
    center: float
    width: float
    parameter_names: ClassVar[tuple[str, ...]] = ("center", "width")

    @model_validator(mode="after")
    def _valid(self) -> "Cosine":
        _positive(width=self.width)
        return self

    def membership(self, x: np.ndarray) -> np.ndarray:
        inside = (x >= self.center - 0.5 * self.width) & (x <= self.center + 0.5 * self.width)
        return np.where(inside, 0.5 * (1.0 + np.cos(2.0 / self.width * np.pi * (x - self.center))), 0.0)

    def mu(self, x: float) -> float:
        if not self.center - 0.5 * self.width <= x <= self.center + 0.5 * self.width:
            return 0.0
        return 0.5 * (1.0 + math.cos(2.0 / self.width * math.pi * (x - self.center)))

    def support(self) -> tuple[float, float]:
        return (self.center - 0.5 * self.width, self.center + 0.5 * self.width)

    def peak(self) -> float:
        return self.center


def _strictly_ordered(names: tuple[str, ...], values: tuple[float, ...]) -> None:
    for (n1, v1), (n2, v2) in zip(zip(names, values), zip(names[1:], values[1:])):
        if not v1 < v2:
            raise ValueError(f"parameters must satisfy {' < '.join(names)}, but {n1}={_fmt(v1)}, {n2}={_fmt(v2)}")


SMOOTH_SHAPES: tuple[type[Term], ...] = (Sigmoid, SigmoidDifference, SigmoidProduct, Bell, SShape, ZShape, PiShape,
                                         TwoSidedGaussian, Cosine)
