"""Credit by rank (RankTester.credited): the reference rows a set of correct equations
earns, against the definition on random systems whose combinations are known.

The reference is R (the Newton–Euler rows, some of them combinations of others or 0 = 0)
and C (the constraints); the correct equations W are combinations of them. The rows T
earned must hold exactly W's directions beyond C — rank(R_T ∪ C) − rank(C) =
rank(W ∪ C) − rank(C): none more, none fewer — and be accounted for by W given the rest:
W with the rows not earned spans the reference. Every covered row is earned. Ranks here
are sympy's, over the rationals, of the coefficient matrices the system was made from."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.verdicts.credit import credited
from fbdcheck.verdicts.engine import RankTester


def form(rng: random.Random, unknowns) -> sympy.Expr:
    return sum((rng.randint(-5, 5) * u for u in unknowns), sympy.Integer(rng.randint(-9, 9)))


def system(rng: random.Random):
    """A random reference (m rows, c constraints) in w unknowns, and correct equations."""
    m, c = rng.randint(1, 4), rng.randint(0, 2)
    unknowns = sympy.symbols(f"u0:{m + c + rng.randint(0, 2)}")
    forms = []
    for _ in range(m):  # now and then a row dependent on those before, or 0 = 0
        kind = rng.choice(["random"] * 4 + ["combination", "zero"])
        if kind == "zero":
            forms.append(sympy.Integer(0))
        elif kind == "combination" and forms:
            forms.append(sympy.expand(sum(rng.randint(-2, 2) * f for f in forms)))
        else:
            forms.append(form(rng, unknowns))
    forms += [form(rng, unknowns) for _ in range(c)]
    alpha = [
        [rng.choice([0, 0, rng.randint(-3, 3)]) for _ in range(m + c)]
        for _ in range(rng.randint(1, m + 1))
    ]
    for row in alpha:  # now and then one equation a multiple of another, or one row alone
        if rng.random() < 0.2:
            row[:] = [2 * a for a in alpha[0]]
        elif rng.random() < 0.2:
            row[:] = [0] * (m + c)
            row[rng.randrange(m + c)] = rng.choice([1, -2])
    equations = [sympy.expand(sum(a * f for a, f in zip(row, forms, strict=True))) for row in alpha]
    return forms, list(unknowns), m, equations


def rank(exprs, unknowns) -> int:
    """The rank of equations ``e = 0`` (their coefficients and constant), over Q."""
    rows = [[e.coeff(u) for u in unknowns] + [e.subs(dict.fromkeys(unknowns, 0))] for e in exprs]
    return sympy.Matrix(rows).rank() if rows else 0


@pytest.mark.parametrize("seed", range(300))
def test_credit_by_rank_holds_the_directions_of_the_right_equations(seed):
    rng = random.Random(seed)
    forms, unknowns, m, equations = system(rng)
    tester = RankTester(forms, unknowns)
    if tester.reference_rank() < rank(forms, unknowns):  # pragma: no cover - p is large
        pytest.skip("a sample point where the reference loses rank")
    rows = [tester.row(e) for e in equations] + tester.reference[m:]
    covered = tester.covered(rows)
    order = list(range(m))
    rng.shuffle(order)
    earned = credited(tester, rows, covered, order)[:m]
    constraints = forms[m:]
    taken = [forms[i] for i in range(m) if earned[i]]
    left = [forms[i] for i in range(m) if not earned[i]]
    floor = rank(constraints, unknowns)
    directions = rank([*equations, *constraints], unknowns) - floor
    assert rank([*taken, *constraints], unknowns) - floor == directions
    assert rank([*equations, *left, *constraints], unknowns) == rank(forms, unknowns)
    assert all(earned[i] for i in range(m) if covered[i])


def test_the_rows_asked_for_last_are_taken_last():
    """u0 + u1 = 0 (R0 + R1, right) for R0: u0 = 0 and R1: u1 = 0 earns one of them: the
    first of the order, whichever it is."""
    u0, u1 = sympy.symbols("u0 u1")
    tester = RankTester([u0, u1], [u0, u1])
    rows = [tester.row(u0 + u1)]
    covered = tester.covered(rows)
    assert covered == [False, False]
    assert credited(tester, rows, covered, [0, 1]) == [True, False]
    assert credited(tester, rows, covered, [1, 0]) == [False, True]
    assert credited(tester, [], [False, False], [0, 1]) == [False, False]  # nothing right


def test_a_row_that_is_zero_or_a_combination_does_not_block_the_others():
    """Found by review: a 0 = 0 row (a particle's moment about its centre), covered by
    anything, counted as a direction taken, and no other row could be earned; a row that is
    a combination of others (moments about a second point) took every direction away."""
    u0, u1 = sympy.symbols("u0 u1")
    for third in (sympy.Integer(0), u0 + u1 - 3):
        tester = RankTester([u0 - 1, u1 - 2, third], [u0, u1])
        rows = [tester.row(u0 + 2 * u1 - 5)]  # R0 + 2·R1: right
        covered = tester.covered(rows)
        assert credited(tester, rows, covered, [0, 1, 2]).count(True) - covered.count(True) == 1
