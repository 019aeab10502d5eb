"""A repaired side's angles that it does not depend on are taken out exactly
(feedback.repair.without_idle_angles), not left to trigsimp and its time limit: a term in
a body's speeds taken along an axis holds the Euler angles only through sin² + cos²."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.feedback.angles import without_idle_angles
from fbdcheck.feedback.repair import tidy_sum
from fbdcheck.field import identically_zero

psi, theta, phi = sympy.symbols("psi theta phi", real=True)
w1, w2, w3, A, C = sympy.symbols("w1 w2 w3 A0 C3", real=True)
ANGLES = (psi, theta, phi)
SPEEDS = (w1, w2, w3)


def in_speeds(rng: random.Random) -> sympy.Expr:
    """A random polynomial in the speeds and inertias, free of the angles."""
    monomials = [a * b for a in SPEEDS for b in SPEEDS] + [w1, w2 * A, w3 * C]
    return sum(
        (rng.randint(-3, 3) * rng.choice([A, C, A - C]) * m for m in rng.sample(monomials, 3)),
        sympy.Integer(0),
    )


def one(rng: random.Random, angle: sympy.Symbol) -> sympy.Expr:
    """1, written as a random product of Pythagorean sums in ``angle``."""
    s, c = sympy.sin(angle), sympy.cos(angle)
    return rng.choice([s**2 + c**2, (s**2 + c**2) ** 2, 2 - s**2 - c**2])


@pytest.mark.parametrize("seed", range(30))
def test_a_term_free_of_the_angles_reads_without_them(seed):
    rng = random.Random(seed)
    term = in_speeds(rng)
    written = sympy.expand(term * one(rng, rng.choice(ANGLES)) + term * (one(rng, psi) - 1))
    assert without_idle_angles(written) == sympy.expand(term)


@pytest.mark.parametrize("seed", range(30))
def test_an_angle_the_side_depends_on_stays_and_the_side_is_the_same(seed):
    """The negative cases: where the side does vary with an angle, that angle is kept, and
    whatever is taken out, the result equals the side (checked in the field)."""
    rng = random.Random(seed)
    kept = rng.choice(ANGLES)
    varying = rng.choice([sympy.sin(kept), sympy.cos(kept) ** 2, sympy.sin(kept) * sympy.cos(kept)])
    side = sympy.expand(in_speeds(rng) * one(rng, rng.choice(ANGLES)) + w1 * varying)
    out = without_idle_angles(side)
    assert kept in out.free_symbols
    assert identically_zero(out - side) is True


def test_an_angle_is_not_set_where_the_side_is_undefined_there():
    """``w1/sin²φ − w1·cos²φ/sin²φ`` is w1, but not at φ = 0: it is left as it is."""
    s, c = sympy.sin(phi), sympy.cos(phi)
    side = w1 / s**2 - w1 * c**2 / s**2
    assert identically_zero(sympy.diff(side, phi)) is True
    assert without_idle_angles(side) == side


def test_tidy_sum_reads_the_term_in_the_speeds_without_trigsimp(monkeypatch):
    """What trigsimp found for the top's gyroscopic term (when it finished in its 0.3 s), now
    found whether it finishes or not."""
    from fbdcheck.feedback import repair

    s, c = sympy.sin(psi), sympy.cos(psi)
    fix = sympy.expand(
        w1 * w3 * (A - C) * (s**2 + c**2) * (sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2)
    )
    monkeypatch.setattr(repair, "has_trig_products", lambda expr: False)  # trigsimp never asked
    assert tidy_sum(fix) == sympy.expand(w1 * w3 * (A - C))


@pytest.mark.parametrize(
    "side",
    [
        sympy.atan2(sympy.sin(phi), sympy.cos(phi)) - phi,  # 0 on (−π, π], 2π after a turn
        sympy.atan(sympy.tan(phi)) - phi,
        sympy.exp(sympy.atan2(sympy.sin(phi), sympy.cos(phi)) - phi),
        sympy.atan2(w1 * sympy.sin(phi), w1 * sympy.cos(phi)) - phi,
        sympy.log(sympy.cos(phi) ** 2) - 2 * sympy.log(sympy.cos(phi)),
    ],
)
def test_an_angle_through_a_branch_or_a_jump_is_never_set(side):
    """Found by review: each has a derivative identically zero in φ and yet is not one
    constant (a branch of atan2 or log); φ is left where it is."""
    assert phi in without_idle_angles(side).free_symbols


def test_a_term_is_worded_in_the_speeds_without_trigsimp(monkeypatch):
    """The top's gyroscopic term, as its diagnosis words it (wording.simple): trigsimp in a
    fresh process sometimes took more than its 0.5 s, and the term was shown in ψ and θ."""
    from fbdcheck.feedback import wording

    s, c = sympy.sin(psi), sympy.cos(psi)
    pythagorean = (s**2 + c**2) / (sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2)
    term = sympy.expand(w2 * w3 * (C - A) * pythagorean)
    monkeypatch.setattr(wording, "has_trig_products", lambda expr: False)  # trigsimp not asked
    wording.simple.cache_clear()
    assert wording.simple(term) == sympy.factor(w2 * w3 * (C - A))


def test_a_side_over_a_common_denominator_is_cancelled_and_keeps_its_value():
    """A new student's driven spring: the expected equation read ``- 2*L0*c*x'/(L0 + x)
    - 2*c*x*x'/(L0 + x) + c*x'`` for ``-c*x'`` (a damper along its spring). The negative
    case: a side whose fraction does not cancel is left as it was."""
    c, x, v, L0, k = sympy.symbols("c x v L0 k")
    side = -2 * L0 * c * v / (L0 + x) - 2 * c * x * v / (L0 + x) + c * v - k * x
    assert tidy_sum(side) == -c * v - k * x
    stays = c * v / (L0 + x) - k * x
    assert tidy_sum(stays) == stays


@pytest.mark.parametrize("seed", range(6))
def test_sin_and_cos_squared_are_one_in_a_side_without_trigsimp(monkeypatch, seed):
    """The exact identity first (mechanics.trig), so no time limit decides the side's form;
    the value is the side's own."""
    import fbdcheck.feedback.repair as repair

    def refused(*args, **kwargs):
        raise AssertionError("trigsimp was asked")

    monkeypatch.setattr(repair.sympy, "trigsimp", refused)
    rng = random.Random(seed)
    rest = in_speeds(rng)
    pythagoras = sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2  # θ is no idle angle here:
    side = rest * pythagoras * sympy.cos(phi) + w1 * sympy.sin(theta)  # sin θ stays
    tidy = tidy_sum(sympy.expand(side))
    assert identically_zero(tidy - side) is True
    assert not tidy.has(sympy.sin(theta) ** 2) and not tidy.has(sympy.cos(theta))


def test_an_expected_equations_coefficients_are_tidied_without_trigsimp(monkeypatch):
    """The expected equation's form may not depend on a time limit: a coefficient that
    sin² + cos² = 1 and cancelling make free of trig products never asks trigsimp (a bead on
    an accelerating hoop read its expected equation two ways by the run)."""
    from fbdcheck.feedback import explanations

    def refused(*args, **kwargs):
        raise AssertionError("trigsimp was asked")

    monkeypatch.setattr(explanations.sympy, "trigsimp", refused)
    n = sympy.Symbol("N")
    pythagoras = sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2
    lhs = n * sympy.cos(phi) / pythagoras + w1 * n / pythagoras
    assert explanations.tidy(lhs, [n]) == n * (w1 + sympy.cos(phi))
