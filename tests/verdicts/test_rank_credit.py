"""Credit by rank (RankTester.credited): the reference rows a set of correct equations
earns, against the definition on random systems whose combinations are known.

The correct equations are ``α·R + β·C`` (R the Newton–Euler rows, C the constraints, all
independent). Then they earn exactly rank(α) rows, a set T of them with α's columns T
independent, every row they cover among them, and no row that none of them uses."""

from __future__ import annotations

import random

import pytest
import sympy

from fbdcheck.verdicts.engine import RankTester


def system(rng: random.Random):
    """A random reference (m rows, c constraints) in w unknowns, and correct equations."""
    m, c = rng.randint(1, 4), rng.randint(0, 2)
    w = m + c + rng.randint(0, 2)
    unknowns = sympy.symbols(f"u0:{w}")
    forms = [
        sum((rng.randint(-5, 5) * u for u in unknowns), sympy.Integer(rng.randint(-9, 9)))
        for _ in range(m + c)
    ]
    alpha = [
        [rng.choice([0, 0, rng.randint(-3, 3)]) for _ in range(m + c)]
        for _ in range(rng.randint(1, m + 1))
    ]
    for row in alpha:  # now and then one equation is a multiple of another, or one row alone
        if rng.random() < 0.2:
            row[:] = [2 * a for a in alpha[0]]
        elif rng.random() < 0.2:
            row[:] = [0] * (m + c)
            row[rng.randrange(m + c)] = rng.choice([1, -2])
    equations = [
        sum((a * f for a, f in zip(row, forms, strict=True)), sympy.Integer(0)) for row in alpha
    ]
    return forms, list(unknowns), m, alpha, equations


@pytest.mark.parametrize("seed", range(300))
def test_credit_by_rank_is_the_rank_of_the_combinations(seed):
    rng = random.Random(seed)
    forms, unknowns, m, alpha, equations = system(rng)
    tester = RankTester(forms, unknowns)
    if tester.reference_rank() != len(forms):
        pytest.skip("the random reference is dependent")
    rows = [tester.row(e) for e in equations] + tester.reference[m:]
    covered = tester.covered(rows)
    order = list(range(m))
    rng.shuffle(order)
    credited = tester.credited(rows, covered, order)[:m]
    taken = [i for i in range(m) if credited[i]]
    along = sympy.Matrix([row[:m] for row in alpha])  # the equations' parts along R
    assert len(taken) == along.rank()
    assert along[:, taken].rank() == len(taken)  # the columns taken are independent
    assert all(credited[i] for i in range(m) if covered[i])
    assert not any(credited[i] for i in range(m) if not any(row[i] for row in alpha))


def test_the_rows_asked_for_last_are_taken_last():
    """u0 + u1 = 0 (R0 + R1, right) for R0: u0 = 0 and R1: u1 = 0 earns one of them: the
    first of the order, whichever it is."""
    u0, u1 = sympy.symbols("u0 u1")
    tester = RankTester([u0, u1], [u0, u1])
    rows = [tester.row(u0 + u1)]
    covered = tester.covered(rows)
    assert covered == [False, False]
    assert tester.credited(rows, covered, [0, 1]) == [True, False]
    assert tester.credited(rows, covered, [1, 0]) == [False, True]
    assert tester.credited([], [False, False], [0, 1]) == [False, False]  # nothing right
