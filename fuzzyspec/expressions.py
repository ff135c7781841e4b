"""Consequent expressions: a tiny, safe arithmetic language (never ``eval``).

Grammar::

    expr   := term (('+' | '-') term)*
    term   := unary (('*' | '/') unary)*
    unary  := ('+' | '-') unary | atom
    atom   := NUMBER | NAME | NAME '(' expr (',' expr)* ')' | '(' expr ')'

Names are constants (folded to numbers when the expression is bound) or variables
(inputs and signals, read from the evaluation environment as crisp numpy values).
Functions: ``sgn`` (sign, 0 at 0), ``side`` (+1 for x ≥ 0, −1 otherwise: a sign that
never vanishes, for "turn toward the fault, left on a tie"), ``abs``, ``min``, ``max``,
``wrap(x, period=360)`` (x into [−period/2, period/2): the difference of two angles).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Mapping, Union

import numpy as np

from .errors import did_you_mean
from .limits import MAX_EXPRESSION_DEPTH, MAX_EXPRESSION_NODES

Value = Union[float, np.ndarray]


def _side(x: Value) -> Value:
    return np.where(np.asarray(x) >= 0.0, 1.0, -1.0)


def _wrap(x: Value, period: Value = 360.0) -> Value:
    """x wrapped into [-period/2, period/2): the difference of two angles (NaN for a period
    of 0, which the engine then reports as a consequent that is not a finite number)."""
    half = np.asarray(period) / 2.0
    with np.errstate(invalid="ignore", divide="ignore"):
        return (np.asarray(x) + half) % np.asarray(period) - half


# name -> (function, fewest arguments, most arguments or None for any number)
FUNCTIONS: dict[str, tuple[Callable[..., Value], int, int | None]] = {
    "sgn": (np.sign, 1, 1),
    "side": (_side, 1, 1),
    "abs": (np.abs, 1, 1),
    "wrap": (_wrap, 1, 2),
    "min": (lambda *a: np.minimum.reduce(np.broadcast_arrays(*a)), 1, None),
    "max": (lambda *a: np.maximum.reduce(np.broadcast_arrays(*a)), 1, None),
}


class ExpressionError(ValueError):
    """A consequent expression that cannot be parsed or bound; message says where."""


@dataclass(frozen=True)
class Number:
    value: float

    def text(self) -> str:
        return repr(self.value).removesuffix(".0") if self.value.is_integer() else repr(self.value)


@dataclass(frozen=True)
class Name:
    name: str

    def text(self) -> str:
        return self.name


@dataclass(frozen=True)
class Unary:
    op: str
    operand: "Node"

    def text(self) -> str:
        return f"{self.op}{_parenthesised(self.operand)}"


@dataclass(frozen=True)
class Binary:
    op: str
    left: "Node"
    right: "Node"

    def text(self) -> str:
        return f"{_parenthesised(self.left)} {self.op} {_parenthesised(self.right)}"


@dataclass(frozen=True)
class Call:
    function: str
    arguments: tuple["Node", ...]

    def text(self) -> str:
        return f"{self.function}({', '.join(a.text() for a in self.arguments)})"


Node = Union[Number, Name, Unary, Binary, Call]


def _parenthesised(node: Node) -> str:
    return f"({node.text()})" if isinstance(node, Binary) else node.text()


_TOKEN = re.compile(
    r"\s*(?:(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][A-Za-z_0-9]*)|(?P<op>[-+*/(),]))"
)


def _tokens(text: str) -> list[tuple[str, str, int]]:
    tokens, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if not match or match.end() == pos:
            raise ExpressionError(f"unexpected character {text[pos:].lstrip()[:1]!r} at position {pos + 1}")
        kind = match.lastgroup or ""
        tokens.append((kind, match[kind], match.start(kind) + 1))
        pos = match.end()
    return tokens


class _Parser:
    """Recursive descent, with the nesting counted so that Python's own recursion limit is
    never what stops a long expression: past :data:`MAX_EXPRESSION_DEPTH` levels (brackets,
    signs and calls, or operators chained in a tree: a sum of n terms is n − 1 levels) or
    :data:`MAX_EXPRESSION_NODES` parts, the expression is refused at the place it crosses."""

    def __init__(self, text: str):
        self.text = text
        self.tokens = _tokens(text)
        self.i = 0
        self.nesting = 0
        self.heights: dict[int, int] = {}   # id(node) -> levels from it down to its deepest leaf

    def made(self, node: Node, *children: Node) -> Node:
        """Record ``node``'s height; refuse it when the tree grows past the limits."""
        height = 1 + max((self.heights[id(c)] for c in children), default=0)
        self.heights[id(node)] = height
        if height > MAX_EXPRESSION_DEPTH:
            raise ExpressionError(f"nested more than {MAX_EXPRESSION_DEPTH} levels deep at position {self.position()}, "
                                  "the most an expression may nest (a sum of n terms counts n − 1; docs/rule-files.md, Limits)")
        if len(self.heights) > MAX_EXPRESSION_NODES:
            raise ExpressionError(f"more than {MAX_EXPRESSION_NODES} numbers, names and operators at position {self.position()}, "
                                  "the most an expression may hold (docs/rule-files.md, Limits)")
        return node

    def enter(self) -> None:
        """One level deeper (a bracket, a sign, a call's arguments)."""
        self.nesting += 1
        if self.nesting > MAX_EXPRESSION_DEPTH:
            raise ExpressionError(f"nested more than {MAX_EXPRESSION_DEPTH} levels deep at position {self.position()}, "
                                  "the most an expression may nest (docs/rule-files.md, Limits)")

    def position(self) -> int:
        token = self.tokens[min(self.i, len(self.tokens)) - 1] if self.tokens else None
        return token[2] if token else 1

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self, value: str | None = None) -> tuple[str, str, int]:
        token = self.peek()
        if token is None:
            raise ExpressionError(f"expression ends early{f', expected {value!r}' if value else ''}")
        if value is not None and token[1] != value:
            raise ExpressionError(f"expected {value!r} at position {token[2]}, found {token[1]!r}")
        self.i += 1
        return token

    def parse(self) -> Node:
        if not self.tokens:
            raise ExpressionError("empty expression")
        node = self.expr()
        if self.peek() is not None:
            kind, value, pos = self.peek()  # type: ignore[misc]
            raise ExpressionError(f"unexpected {value!r} at position {pos}")
        return node

    def expr(self) -> Node:
        node = self.term()
        while (tok := self.peek()) and tok[1] in "+-" and tok[0] == "op":
            self.take()
            right = self.term()
            node = self.made(Binary(tok[1], node, right), node, right)
        return node

    def term(self) -> Node:
        node = self.unary()
        while (tok := self.peek()) and tok[1] in "*/" and tok[0] == "op":
            self.take()
            right = self.unary()
            node = self.made(Binary(tok[1], node, right), node, right)
        return node

    def unary(self) -> Node:
        tok = self.peek()
        if tok and tok[0] == "op" and tok[1] in "+-":
            self.take()
            self.enter()
            operand = self.unary()
            self.nesting -= 1
            return self.made(Unary(tok[1], operand), operand)
        return self.atom()

    def atom(self) -> Node:
        kind, value, pos = self.take()
        if kind == "number":
            number = float(value)
            if not math.isfinite(number):
                raise ExpressionError(f"the number {value} at position {pos} is too large (beyond ±1.8e308, a double's range)")
            return self.made(Number(number))
        if kind == "name":
            if (nxt := self.peek()) and nxt[1] == "(":
                return self.call(value, pos)
            return self.made(Name(value))
        if value == "(":
            self.enter()
            node = self.expr()
            self.take(")")
            self.nesting -= 1
            return node
        raise ExpressionError(f"unexpected {value!r} at position {pos}")

    def call(self, function: str, pos: int) -> Node:
        if function not in FUNCTIONS:
            raise ExpressionError(f"unknown function '{function}'{did_you_mean(function, FUNCTIONS)} at position {pos}")
        self.take("(")
        self.enter()
        arguments = [self.expr()]
        while (tok := self.peek()) and tok[1] == ",":
            self.take()
            arguments.append(self.expr())
        self.take(")")
        self.nesting -= 1
        _, fewest, most = FUNCTIONS[function]
        if len(arguments) < fewest or (most is not None and len(arguments) > most):
            expected = f"{fewest}" if fewest == most else f"{fewest} to {most}" if most else f"at least {fewest}"
            raise ExpressionError(f"'{function}' takes {expected} argument(s), got {len(arguments)}")
        return self.made(Call(function, tuple(arguments)), *arguments)


def parse(text: str | float | int) -> Node:
    """Parse a consequent written in a rule file (a number is already an expression)."""
    if isinstance(text, bool):
        raise ExpressionError(f"expected a number or an expression, got {text!r}")
    if isinstance(text, (int, float)):
        if not math.isfinite(float(text)):
            raise ExpressionError(f"{text!r} is not a finite number")
        return Number(float(text))
    return _Parser(str(text)).parse()


def names(node: Node) -> set[str]:
    """Every name the expression refers to (constants and variables)."""
    if isinstance(node, Name):
        return {node.name}
    if isinstance(node, Unary):
        return names(node.operand)
    if isinstance(node, Binary):
        return names(node.left) | names(node.right)
    if isinstance(node, Call):
        return set().union(*(names(a) for a in node.arguments))
    return set()


@dataclass(frozen=True)
class BoundExpression:
    """An expression with constants folded in; ``variables`` are read at evaluation."""

    node: Node
    variables: frozenset[str]
    constant_value: float | None  # set when the expression does not depend on variables

    def __call__(self, env: Mapping[str, Value]) -> Value:
        if self.constant_value is not None:
            return self.constant_value
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # inf and NaN are reported by fuzzyspec.finite
            return _evaluate(self.node, env)

    def text(self) -> str:
        return self.node.text()


def bind(node: Node, constants: Mapping[str, float], variables: set[str] | frozenset[str]) -> BoundExpression:
    """Fold constants; every remaining name must be a known variable."""
    folded = _fold(node, constants, variables)
    used = frozenset(names(folded))
    value = folded.value if isinstance(folded, Number) else None
    return BoundExpression(folded, used, value)


def _fold(node: Node, constants: Mapping[str, float], variables: set[str] | frozenset[str]) -> Node:
    if isinstance(node, Number):
        return node
    if isinstance(node, Name):
        if node.name in constants:
            return Number(float(constants[node.name]))
        if node.name in variables:
            return node
        known = list(constants) + list(variables)
        raise ExpressionError(f"unknown name '{node.name}'{did_you_mean(node.name, known)}: not a constant, input or signal")
    if isinstance(node, Unary):
        operand = _fold(node.operand, constants, variables)
        if isinstance(operand, Number):
            return Number(-operand.value if node.op == "-" else operand.value)
        return Unary(node.op, operand)
    if isinstance(node, Binary):
        left, right = _fold(node.left, constants, variables), _fold(node.right, constants, variables)
        if isinstance(left, Number) and isinstance(right, Number):
            value = float(_evaluate(Binary(node.op, left, right), {}))
            if not np.isfinite(value):
                raise ExpressionError(f"'{Binary(node.op, left, right).text()}' is not a finite number (division by zero?)")
            return Number(value)
        return Binary(node.op, left, right)
    arguments = tuple(_fold(a, constants, variables) for a in node.arguments)
    if all(isinstance(a, Number) for a in arguments):
        value = float(_evaluate(Call(node.function, arguments), {}))
        if not np.isfinite(value):
            raise ExpressionError(f"'{Call(node.function, arguments).text()}' is not a finite number (a period of 0?)")
        return Number(value)
    return Call(node.function, arguments)


def _evaluate(node: Node, env: Mapping[str, Value]) -> Value:
    if isinstance(node, Number):
        return node.value
    if isinstance(node, Name):
        return env[node.name]
    if isinstance(node, Unary):
        value = _evaluate(node.operand, env)
        return -value if node.op == "-" else value
    if isinstance(node, Binary):
        left, right = _evaluate(node.left, env), _evaluate(node.right, env)
        if node.op == "+":
            return left + right
        if node.op == "-":
            return left - right
        if node.op == "*":
            return left * right
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.divide(left, right)
    function = FUNCTIONS[node.function][0]
    return function(*(_evaluate(a, env) for a in node.arguments))
