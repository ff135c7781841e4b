"""Consequent expressions: parsed into a tree, constants folded, variables read later."""

import numpy as np
import pytest

from fuzzyspec.expressions import ExpressionError, bind, parse


def value(text, constants=None, env=None):
    bound = bind(parse(text), constants or {}, set(env or {}))
    return bound(env or {})


@pytest.mark.parametrize(
    "text, expected",
    [
        ("1 + 2 * 3", 7.0),
        ("(1 + 2) * 3", 9.0),
        ("-2 * 3", -6.0),
        ("- -2", 2.0),
        ("8 / 4 / 2", 1.0),
        ("10 - 4 - 3", 3.0),
        ("1.5e1", 15.0),
        (".5", 0.5),
        ("abs(-3)", 3.0),
        ("min(3, 1, 2)", 1.0),
        ("max(3, 1, 2)", 3.0),
        ("sgn(-0.1)", -1.0),
        ("sgn(0)", 0.0),
        ("side(0)", 1.0),
        ("side(-2)", -1.0),
        ("wrap(190)", -170.0),
        ("wrap(-180)", -180.0),
        ("wrap(540)", -180.0),
        ("wrap(7, 4)", -1.0),
    ],
)
def test_arithmetic(text, expected):
    assert value(text) == pytest.approx(expected)


def test_constants_fold_and_variables_stay():
    bound = bind(parse("-sgn(theta_boundary) * L3"), {"L3": 12.0}, {"theta_boundary"})
    assert bound.constant_value is None
    assert bound.variables == frozenset({"theta_boundary"})
    assert bound({"theta_boundary": 40.0}) == -12.0
    assert bound({"theta_boundary": -40.0}) == 12.0
    assert bind(parse("1.5 * L2"), {"L2": 4.0}, set()).constant_value == 6.0
    assert bind(parse("+L1"), {"L1": 2.0}, set()).constant_value == 2.0


def test_variables_broadcast_over_arrays():
    bound = bind(parse("sgn(t) * L"), {"L": 3.0}, {"t"})
    assert bound({"t": np.array([-5.0, 0.0, 7.0])}) == pytest.approx([-3.0, 0.0, 3.0])


def test_text_form_reparses_to_the_same_tree():
    for text in ("-sgn(theta) * L3", "1.5 * (a + b) / 2", "max(a, -b, 3)"):
        node = parse(text)
        assert parse(node.text()) == node


@pytest.mark.parametrize(
    "text, words",
    [
        ("", "empty"),
        ("1 +", "ends early"),
        ("(1 + 2", "expected '\\)'"),
        ("1 2", "unexpected '2'"),
        ("2 ** 3", "unexpected '\\*'"),
        ("foo(1)", "unknown function 'foo'"),
        ("sgn(1, 2)", "takes 1 argument"),
        ("wrap(1, 2, 3)", "takes 1 to 2 argument"),
        ("__import__('os')", "unexpected character"),
        ("a.b", "unexpected"),
    ],
)
def test_syntax_errors(text, words):
    with pytest.raises(ExpressionError, match=words):
        bind(parse(text), {}, {"a", "b"})


def test_unknown_names_are_errors_with_a_suggestion():
    with pytest.raises(ExpressionError, match="unknown name 'theta_faul' \\(did you mean 'theta_fault'\\?\\)"):
        bind(parse("sgn(theta_faul) * 2"), {}, {"theta_fault"})


def test_division_by_zero_in_constants_is_an_error():
    with pytest.raises(ExpressionError, match="finite"):
        bind(parse("L1 / 0"), {"L1": 1.0}, set())


def test_booleans_are_not_numbers():
    with pytest.raises(ExpressionError):
        parse(True)
