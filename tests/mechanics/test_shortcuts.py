"""The mechanics stage's shortcuts against what they stand for: a difference of two sums with
their shared terms cancelled first is ``a - b`` itself, and a time derivative asked only about
the symbols a term holds is the chain rule over every coordinate."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.mechanics.kinematics import Reduction, partial, time_derivative
from fbdcheck.mechanics.misreadings import StillFrames
from fbdcheck.mechanics.symbols import TIME_SYMBOL, coordinate_symbol
from fbdcheck.mechanics.vectors import difference

L, m = sympy.symbols("L m", positive=True)
NAMES = ["theta1", "theta2", "x"]
Q = [coordinate_symbol(q, k) for q in NAMES for k in (0, 1)]


def a_term(rng: random.Random) -> sympy.Expr:
    """A term as positions and rates have them: a number, or a coefficient times a product
    of a length, a sine or cosine of a coordinate and a rate."""
    coefficient = sympy.Rational(rng.randint(-3, 3) or 1, rng.choice([1, 2, 3]))
    if rng.random() < 0.15:
        return coefficient
    factors = [rng.choice([L, m, sympy.Integer(1)])]
    q = rng.choice(Q[::2])
    factors.append(rng.choice([sympy.sin, sympy.cos])(q))
    if rng.random() < 0.5:
        factors.append(rng.choice(Q[1::2]) ** rng.choice([1, 2]))
    if rng.random() < 0.1:
        factors.append(sympy.Float(0.5))
    return coefficient * sympy.Mul(*factors)


@pytest.mark.parametrize("seed", range(80))
def test_a_difference_of_sums_is_a_minus_b(seed):
    rng = random.Random(seed)
    shared = [a_term(rng) for _ in range(rng.randint(0, 6))]
    a = sympy.Add(*shared, *(a_term(rng) for _ in range(rng.randint(0, 3))))
    b = sympy.Add(*shared, *(a_term(rng) for _ in range(rng.randint(0, 3))))
    if rng.random() < 0.2:
        b = a  # all of it shared
    assert difference(a, b) == a - b
    assert difference(b, a) == b - a


def test_a_difference_of_a_sum_and_something_else_is_a_minus_b():
    x = Q[0]
    for a, b in [
        (L * sympy.sin(x) + 1, L),
        (L, L * sympy.sin(x) + 1),
        (L, m),
        (sympy.Integer(0), L + m),
    ]:
        assert difference(a, b) == a - b


def chain_rule(expr: sympy.Expr, coordinates: list[str]) -> sympy.Expr:
    """d/dt over every coordinate in turn, as the definition has it."""
    total = partial(expr, TIME_SYMBOL)
    for q in coordinates:
        q0, q1, q2 = (coordinate_symbol(q, k) for k in range(3))
        total += partial(expr, q0) * q1 + partial(expr, q1) * q2
    return total


@pytest.mark.parametrize("seed", range(40))
def test_a_time_derivative_asks_only_about_the_symbols_of_its_term(seed):
    rng = random.Random(seed)
    expr = sympy.Add(*(a_term(rng) for _ in range(rng.randint(1, 5))))
    if rng.random() < 0.3:
        expr += TIME_SYMBOL * L
    assert sympy.expand(time_derivative(expr, NAMES) - chain_rule(expr, NAMES)) == 0


def test_a_time_derivative_of_an_acceleration_is_refused_naming_it():
    with pytest.raises(ValueError, match="containing theta2''"):
        time_derivative(L * coordinate_symbol("theta2", 2) * coordinate_symbol("x", 2), NAMES)


@pytest.mark.parametrize("seed", range(40))
def test_a_second_derivative_term_by_term_is_the_derivative_of_the_derivative(seed):
    """Reduction.second_derivative (the acceleration straight from a position), with a
    constraint and in a subclass that changes d/dt (the misreading of a turning frame as
    still): the same expression as differentiating twice, each time as a whole."""
    rng = random.Random(seed)
    positions = [sympy.Add(*(a_term(rng) for _ in range(rng.randint(1, 5)))) for _ in range(3)]
    positions = [p.xreplace({q: 0 for q in Q[1::2]}) for p in positions]  # no rates
    positions[0] += TIME_SYMBOL * L * sympy.sin(Q[0])
    for kind in (Reduction, StillFrames):
        red = kind(NAMES)
        if seed % 2:
            red.add(coordinate_symbol("x"), L * sympy.cos(Q[0]))  # x fixed by theta1
            red.add(coordinate_symbol("x", 1), red.derivative(L * sympy.cos(Q[0])))
            red.add(coordinate_symbol("x", 2), red.derivative(red.substitutions[Q[5 - 1]]))
        for p in positions:
            assert red.second_derivative(p) == kind(NAMES, dict(red.substitutions)).derivative(
                kind(NAMES, dict(red.substitutions)).derivative(p)
            )
