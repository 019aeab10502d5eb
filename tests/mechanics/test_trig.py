"""The exact, quick trig tidy used in place of trigsimp where a step's form must not depend
on its time limit (mechanics.trig.pythagorean), and the unit-vector magnitude of a force
(mechanics.mistakes): each checked against the field, with its negative cases."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.field import identically_zero
from fbdcheck.mechanics.mistakes import _along_a_unit_vector, magnitude
from fbdcheck.mechanics.trig import pythagorean

a, b, m, g, mu, P = sympy.symbols("alpha beta m g mu P", positive=True)
N = sympy.Symbol("N")
s, c = sympy.sin, sympy.cos


def random_trig(rng: random.Random, terms: int) -> sympy.Expr:
    atoms = [s(a), c(a), s(b), c(b), s(a + b), c(a - b), m, g, mu]
    return sympy.Add(
        *(
            rng.randint(-3, 3) * sympy.Mul(*rng.sample(atoms, rng.randint(1, 3)))
            for _ in range(terms)
        )
    )


@pytest.mark.parametrize("seed", range(12))
def test_the_tidy_form_has_the_same_value(seed):
    rng = random.Random(seed)
    numerator, denominator = random_trig(rng, 4), random_trig(rng, 3)
    pythagoras = s(b) ** 2 + c(b) ** 2
    expr = numerator * pythagoras / (denominator * (s(a) ** 2 + c(a) ** 2))
    if denominator == 0:
        return
    tidy = pythagorean(expr)
    assert tidy is not None
    assert identically_zero(tidy - expr) is True
    assert identically_zero(tidy - expr + 1) is False  # the field test can fail


def test_the_identity_is_used_and_what_cancels_cancels():
    numerator = -P * s(b) * c(a) + P * s(a + b) + g * m * s(b) ** 2 - g * m
    denominator = P * s(b) * c(a + b) - P * s(a + b) * c(b) + g * m * c(b)
    assert pythagorean(numerator / denominator) == -c(b)
    assert pythagorean((2 * mu * s(b) - c(b)) / (s(b) ** 2 + c(b) ** 2)) == 2 * mu * s(b) - c(b)
    assert pythagorean(g * m * s(b) ** 2) == g * m * s(b) ** 2  # no worse than it was


@pytest.mark.parametrize("expr", [sympy.sqrt(s(b) + 2), sympy.exp(b) * s(b), sympy.Abs(c(b))])
def test_what_is_no_rational_function_of_sines_and_cosines_is_left(expr):
    assert pythagorean(expr) is None


@pytest.mark.parametrize(
    ("vector", "size"),
    [
        ([m * g * s(b), -m * g * c(b)], g * m),
        ([-mu * N * c(b), -mu * N * s(b)], mu * N),
        ([P * c(a + b), P * s(a + b)], P),
        ([3 * m * c(b), -3 * m * s(b), 0], 3 * m),
    ],
)
def test_a_force_along_a_unit_vector_has_its_common_factor_for_magnitude(vector, size):
    assert _along_a_unit_vector(vector) == size
    assert magnitude(vector) == size  # the same as trigsimp's way found


@pytest.mark.parametrize(
    "vector",
    [
        [m * g * s(b), m * c(b)],  # no common factor: not m·g times a unit vector
        [m * g * s(b), 2 * m * g * c(b)],  # (sin β, 2·cos β) is no unit vector
        [m * g * (s(b) + c(b)), m * g * c(b)],
        [m * g, m * g],  # √2·m·g: no monomial length along a unit vector
    ],
)
def test_any_other_vector_is_not_taken_for_one(vector):
    assert _along_a_unit_vector(vector) is None
