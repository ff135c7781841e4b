"""Consequent expressions compiled to closures over plain floats (the scalar fast path).

Same results as :func:`fuzzyspec.expressions._evaluate` on floats — including numpy's
division (x/0 is ±inf or NaN, not an exception) and NaN propagation through min and
max — without walking the tree or calling numpy per node.
"""

from __future__ import annotations

import math
from typing import Callable, Mapping

from .expressions import Binary, Name, Node, Number, Unary

FloatKernel = Callable[[Mapping[str, float]], float]


def compile_expression(node: Node) -> FloatKernel:
    if isinstance(node, Number):
        value = float(node.value)
        return lambda env: value
    if isinstance(node, Name):
        name = node.name
        return lambda env: env[name]
    if isinstance(node, Unary):
        operand = compile_expression(node.operand)
        return (lambda env: -operand(env)) if node.op == "-" else operand
    if isinstance(node, Binary):
        return _binary(node.op, compile_expression(node.left), compile_expression(node.right))
    return _call(node.function, [compile_expression(a) for a in node.arguments])


def _binary(op: str, left: FloatKernel, right: FloatKernel) -> FloatKernel:
    if op == "+":
        return lambda env: left(env) + right(env)
    if op == "-":
        return lambda env: left(env) - right(env)
    if op == "*":
        return lambda env: left(env) * right(env)
    return lambda env: _divide(left(env), right(env))


def _divide(a: float, b: float) -> float:
    if b != 0.0:
        return a / b
    if a != a or a == 0.0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def _sgn(x: float) -> float:
    if x != x:
        return math.nan
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def _wrap(x: float, period: float = 360.0) -> float:
    if period == 0.0:
        return math.nan  # numpy's x % 0 (Python's raises): reported as a consequent that is not finite
    half = period / 2.0
    return (x + half) % period - half


def _nan_min(*values: float) -> float:
    return math.nan if any(v != v for v in values) else min(values)


def _nan_max(*values: float) -> float:
    return math.nan if any(v != v for v in values) else max(values)


_FUNCTIONS: dict[str, Callable[..., float]] = {
    "sgn": _sgn,
    "side": lambda x: 1.0 if x >= 0.0 else -1.0,
    "abs": abs,
    "wrap": _wrap,
    "min": _nan_min,
    "max": _nan_max,
}


def _call(function: str, arguments: list[FloatKernel]) -> FloatKernel:
    f = _FUNCTIONS[function]
    if len(arguments) == 1:
        (only,) = arguments
        return lambda env: f(only(env))
    return lambda env: f(*[a(env) for a in arguments])
