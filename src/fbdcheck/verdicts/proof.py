"""The ``proof`` mode: a symbolic certificate for what the exact test found.

The exact test says *which* reference rows a correct equation combines; here
sympy solves for the multipliers on a set of pivot columns and shows that what
is left is zero. Success is a proof; running out of time or failing to
simplify leaves the verdict ``undecided``. A ``wrong`` verdict needs no extra
work: a non-zero minor at one exact point already proves the rank grew.

What is left is shown zero by algebra, not by a search of rewrites: each sine and
cosine becomes a Laurent polynomial in z = e^{i·b/L}, computed in a polynomial ring
(:mod:`.laurent`); for the trigonometric polynomials of mechanics that is decisive
where ``trigsimp`` searches. Only what it cannot show goes to sympy's simplifiers.
"""

from __future__ import annotations

import sympy

from .engine import Membership, RankTester, Row
from .laurent import minors_vanish


def simplifies_to_zero(expr: sympy.Expr) -> bool:
    """Cheap rewrites first, then trigsimp, then simplify: where the polynomial proof of
    :mod:`.laurent` needs a relation it does not see (a root squared inside a sum)."""
    for step in (sympy.expand, sympy.cancel, sympy.trigsimp, sympy.simplify):
        expr = step(expr)
        if expr == 0:
            return True
    return False


def pivot_columns(values: list[list], backend, width: int) -> list[int]:
    """Columns on which the rows (as evaluated at a point) are independent."""
    chosen: list[int] = []
    for col in range(width):
        trial = chosen + [col]
        if backend.rank([[row[c] for c in trial] for row in values], len(trial)) == len(trial):
            chosen = trial
        if len(chosen) == len(values):
            break
    return chosen


def certify(tester: RankTester, row: Row, found: Membership) -> bool:
    """Prove symbolically that ``row`` is a combination of the reference rows the rank test
    found, without dividing: with A the rows' entries on k pivot columns (det A ≠ 0, as its
    value at a sample point shows), the student's row s is λ·rows exactly when every
    (k+1)-minor [A a_j; s_A s_j] vanishes identically — det A · (s_j − s_A·A⁻¹·a_j).
    """
    if found.status == "zero":
        zeros = [[[c]] for c in row.coefficients]
        return minors_vanish(zeros) or all(simplifies_to_zero(c) for c in row.coefficients)
    indices = [found.proportional_to] if found.proportional_to is not None else found.involved
    if not indices:
        return False
    sample = tester.sample(0, 0)
    values = [sample.reference[i] for i in indices]
    pivots = pivot_columns(values, tester.backend, tester.width)
    if len(pivots) != len(indices) or sample.approximate:
        return False
    reference = [tester.reference[i].coefficients for i in indices]
    student = row.coefficients
    minors = [
        [[r[p] for p in pivots] + [r[j]] for r in reference]
        + [[student[p] for p in pivots] + [student[j]]]
        for j in range(tester.width)
        if j not in pivots
    ]
    if minors_vanish(minors):
        return True
    return all(simplifies_to_zero(sympy.Matrix(m).det(method="berkowitz")) for m in minors)
