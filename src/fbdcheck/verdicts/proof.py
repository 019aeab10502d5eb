"""The ``proof`` mode: a symbolic certificate for what the exact test found.

The exact test says *which* reference rows a correct equation combines; here
sympy solves for the multipliers on a set of pivot columns and simplifies what
is left to zero. Success is a proof; running out of time or failing to
simplify leaves the verdict ``undecided``. A ``wrong`` verdict needs no extra
work: a non-zero minor at one exact point already proves the rank grew.
"""

from __future__ import annotations

import sympy

from .engine import Membership, RankTester, Row


def simplifies_to_zero(expr: sympy.Expr) -> bool:
    """Cheap rewrites first, then trigsimp, then simplify."""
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
    """Prove symbolically that ``row`` is the combination the rank test found."""
    if found.status == "zero":
        return all(simplifies_to_zero(c) for c in row.coefficients)
    indices = [found.proportional_to] if found.proportional_to is not None else found.involved
    if not indices:
        return False
    sample = tester.sample(0, 0)
    values = [sample.reference[i] for i in indices]
    pivots = pivot_columns(values, tester.backend, tester.width)
    if len(pivots) != len(indices):
        return False
    reference = sympy.Matrix([tester.reference[i].coefficients for i in indices])
    student = sympy.Matrix([row.coefficients])
    multipliers = reference[:, pivots].T.LUsolve(student[:, pivots].T)
    residual = student - multipliers.T * reference
    return all(simplifies_to_zero(e) for e in residual)
