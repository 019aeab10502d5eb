"""The factors of a projection, solved by Cramer's rule and tidied exactly: the same values
as the linear system's own solution, and rejected (before any tidying) where one changes
with a rate or an unknown — no direction."""

from __future__ import annotations

import sympy

from fbdcheck.field import identically_zero
from fbdcheck.verdicts.projection import changes_with, solve

b, mu, w, n = sympy.symbols("beta mu w N")
s, c = sympy.sin(b), sympy.cos(b)


def test_the_factors_are_the_systems_solution_tidied():
    a = sympy.Matrix([[c, -s], [s, c], [1, 1]])
    rhs = sympy.Matrix([2 * mu * s * s + c * c, s * c, 0])
    factors = solve(a, rhs, [0, 1], set())
    assert factors is not None
    exact = a.extract([0, 1], [0, 1]).LUsolve(rhs.extract([0, 1], [0]))
    assert all(identically_zero(f - e) for f, e in zip(factors, exact, strict=True))
    # by hand: the inverse of a turn is its transpose, and sin² + cos² = 1
    assert factors == [(2 * mu * s**2 + 1) * c, -2 * mu * s**3]


def test_a_factor_that_changes_with_a_rate_rejects_the_subsystem():
    a = sympy.Matrix([[c, -s], [s, c]])
    assert solve(a, sympy.Matrix([w * c, 0]), [0, 1], {w}) is None  # w·cos² β: not geometric
    assert solve(a, sympy.Matrix([c, s]), [0, 1], {w}) == [1, 0]


def test_a_symbol_that_cancels_is_no_change():
    assert not changes_with((w * s + w * c) / (w * (s + c)), {w})  # 1, whatever w is
    assert changes_with(w * s / (s + c), {w})
    assert not changes_with(mu * s, {w, n})
