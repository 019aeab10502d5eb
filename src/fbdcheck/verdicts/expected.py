"""The expected value of an answer: the quantity solved from the reference, exactly.

Solving the whole reference symbolically (``linsolve``) is slow in 3D (seconds) and picks
pivots sympy cannot tell from zero: ``sin(Ωt)²·Mx + cos(Ωt)²·Mx − Mx`` divides by zero
and the value comes out ``nan``. Here the field decides instead, as it decides every
verdict: at a sample point (:class:`RankTester`, mod p) it finds whether the quantity is
determined, a minimal set of reference rows whose span holds it and a square block of
them that is invertible there — so invertible. Only that block is solved symbolically, by
elimination whose pivots are non-zero at the point (so never an expression that is zero)
and whose entries are zero exactly where the field says so. The value is then tidied
briefly and must pass the rank test itself; whatever cannot be done in time or does not
pass is no value, with the reason — never ``nan``, ``zoo`` or ``oo``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..deadline import OutOfTime, step_limit
from ..field import PRIME, Resample, inverse
from .engine import SLOTS, RankTester, Row, rank

SOLVE_SECONDS = 1.0  # for solving the block and writing the value out
TIDY_SECONDS = 1.0  # for writing the value in a normal form
NOT_NUMBERS = (sympy.nan, sympy.zoo, sympy.oo, -sympy.oo)


@dataclass
class Sampled:
    """The reference rows (unknowns' coefficients, then the rest) and the quantity's row at
    one sample point of each slot, in F_p."""

    reference: list[list[list[int]]]
    quantity: list[list[int]]


def sampled(tester: RankTester, quantity: Row) -> Sampled | None:
    """The rows at a defined point of each slot; None if the quantity is not linear in the
    unknowns or undefined at every point."""
    out = Sampled([], [])
    for slot in range(len(SLOTS)):
        try:
            sample, values, linear = tester.evaluate(quantity, slot)
        except Resample:
            return None
        if not linear:
            return None
        out.reference.append([list(r) for r in sample.reference])
        out.quantity.append(list(values))
    return out


def _spans(rows: list[list[int]], row: list[int], width: int) -> bool:
    return rank([*rows, row], width) == rank(rows, width)


def determined(tester: RankTester, values: Sampled) -> bool:
    """Whether the reference determines the quantity: its coefficients lie in the span of
    the reference's coefficients of the unknowns, at both points."""
    n = len(tester.unknowns)
    return all(
        _spans([r[:n] for r in ref], q[:n], n)
        for ref, q in zip(values.reference, values.quantity, strict=True)
    )


def support(tester: RankTester, values: Sampled) -> list[int]:
    """A minimal set of reference rows whose unknowns' coefficients span the quantity's (at
    both points): the simplest rows first, then every row that can go, the largest first."""
    n = len(tester.unknowns)
    size = [sympy.count_ops(r.expr) for r in tester.reference]
    order = sorted(range(len(tester.reference)), key=lambda i: size[i])

    def spans(rows: list[int]) -> bool:
        return all(
            _spans([ref[i][:n] for i in rows], q[:n], n)
            for ref, q in zip(values.reference, values.quantity, strict=True)
        )

    chosen: list[int] = []
    for i in order:
        chosen.append(i)
        if spans(chosen):
            break
    for i in sorted(chosen, key=lambda i: -size[i]):
        rest = [j for j in chosen if j != i]
        if spans(rest):
            chosen = rest
    return sorted(chosen)


def columns(block: list[list[int]], width: int) -> list[int]:
    """Columns (unknowns) in which the rows of ``block`` are independent at the point."""
    out: list[int] = []
    for j in range(width):
        trial = [*out, j]
        if rank([[r[k] for k in trial] for r in block], len(trial)) == len(trial):
            out = trial
        if len(out) == len(block):
            break
    return out


def eliminate(
    matrix: list[list[sympy.Expr]], rhs: list[sympy.Expr], at: list[list[int]], at_rhs: list[int]
) -> list[sympy.Expr]:
    """x with ``matrix·x = rhs``, by elimination with pivots whose value at the point
    (``at``, ``at_rhs``: the same system in F_p) is non-zero, the simplest such; an entry
    whose value becomes zero is set to exactly 0. The matrix is invertible at the point."""
    a = [list(r) for r in matrix]
    b = list(rhs)
    va, vb = [list(r) for r in at], list(at_rhs)
    size = len(a)
    for k in range(size):
        candidates = [i for i in range(k, size) if va[i][k] % PRIME]
        p = min(candidates, key=lambda i: sympy.count_ops(a[i][k]))
        a[k], a[p], va[k], va[p] = a[p], a[k], va[p], va[k]
        b[k], b[p], vb[k], vb[p] = b[p], b[k], vb[p], vb[k]
        pivot_inverse = inverse(va[k][k])
        for i in range(size):
            if i == k or not va[i][k] % PRIME:
                continue
            factor, vfactor = a[i][k] / a[k][k], va[i][k] * pivot_inverse % PRIME
            for j in range(k, size):
                va[i][j] = (va[i][j] - vfactor * va[k][j]) % PRIME
                a[i][j] = a[i][j] - factor * a[k][j] if va[i][j] else sympy.Integer(0)
            vb[i] = (vb[i] - vfactor * vb[k]) % PRIME
            b[i] = b[i] - factor * b[k] if vb[i] else sympy.Integer(0)
    return [b[i] / a[i][i] for i in range(size)]


def solved(tester: RankTester, quantity: Row, values: Sampled, rows: list[int]) -> sympy.Expr:
    """The quantity on the reference's solutions: with the rows S of :func:`support` and λ
    such that λ·A_S is the quantity's coefficients, it is (its rest) − λ·(the rows' rests)."""
    n = len(tester.unknowns)
    point = values.reference[0]
    block = [point[i][:n] for i in rows]
    cols = columns(block, n)
    # λ·A_{S,J} = c_J, i.e. A_{S,J}ᵀ·λ = c_J: entries zero at the point are exactly zero
    matrix = [
        [tester.reference[i].coefficients[j] if point[i][j] else sympy.Integer(0) for i in rows]
        for j in cols
    ]
    at = [[point[i][j] for i in rows] for j in cols]
    c = values.quantity[0]
    rhs = [quantity.coefficients[j] if c[j] else sympy.Integer(0) for j in cols]
    multipliers = eliminate(matrix, rhs, at, [c[j] for j in cols])
    rests = [tester.reference[i].coefficients[-1] for i in rows]
    return quantity.coefficients[-1] - sum(
        (m * r for m, r in zip(multipliers, rests, strict=True)), sympy.Integer(0)
    )


def tidy(value: sympy.Expr) -> sympy.Expr:
    """The value in a normal form modulo sin² + cos² = 1, briefly: sums of angles expanded,
    then numerator and denominator as polynomials with, per angle, no square of its sine
    (or of its cosine, if that is shorter), cancelled, then factored. What is not done
    within :data:`TIDY_SECONDS` is left as it stands (the shortest form so far)."""
    best = [value]
    deadline = None  # unbound if an outer deadline passes as the step's is set
    try:
        with step_limit(TIDY_SECONDS, "tidying the expected value") as deadline:
            expanded = sympy.expand_trig(value)
            numerator, denominator = sympy.fraction(sympy.together(expanded))
            angles = sorted({f.args[0] for f in expanded.atoms(sympy.sin, sympy.cos)}, key=str)
            sines: set[sympy.Expr] = set()
            best[0] = _normal(numerator, denominator, sines)
            for angle in angles:
                trial = _normal(numerator, denominator, sines | {angle})
                if sympy.count_ops(trial) < sympy.count_ops(best[0]):
                    best[0], sines = trial, sines | {angle}
            best[0] = sympy.factor(best[0])
    except OutOfTime as exc:
        if deadline is None or exc.deadline is not deadline:
            raise  # an outer deadline (the answer's, the file's) has passed
    except Exception:  # sympy failing on a form leaves the shortest so far
        pass
    return best[0] if not best[0].has(*NOT_NUMBERS) else value


def _normal(numerator: sympy.Expr, denominator: sympy.Expr, sines: set[sympy.Expr]) -> sympy.Expr:
    """numerator/denominator with the squares reduced, and cancelled."""
    return sympy.cancel(_reduced(numerator, sines) / _reduced(denominator, sines))


def _reduced(expr: sympy.Expr, sines: set[sympy.Expr]) -> sympy.Expr:
    """A polynomial in sines and cosines with sin(a)² = 1 − cos(a)² (cos(a)² = 1 − sin(a)²
    for the angles in ``sines``) applied until no such square is left."""
    expr = sympy.expand(expr)
    swaps: dict[sympy.Expr, sympy.Expr] = {}
    for power in expr.atoms(sympy.Pow):
        base, n = power.args
        if not (n.is_Integer and n >= 2 and isinstance(base, (sympy.sin, sympy.cos))):
            continue
        angle = base.args[0]
        if isinstance(base, sympy.sin) != (angle in sines):
            other = sympy.cos(angle) if isinstance(base, sympy.sin) else sympy.sin(angle)
            swaps[power] = base ** (n % 2) * (1 - other**2) ** (n // 2)
    return sympy.expand(expr.xreplace(swaps)) if swaps else expr


@dataclass
class Expected:
    """The expected value (None if it cannot be given, ``reason`` says why) and whether the
    reference determines the quantity at all (None: it cannot be evaluated)."""

    value: sympy.Expr | None
    reason: str = ""
    determined: bool | None = True
    support: list[int] | None = None  # reference rows that determine it (None: not found)


def expected_value(tester: RankTester, quantity: Row) -> Expected:
    """The quantity solved from the reference (in ``tester``'s field, which must be F_p)."""
    values = sampled(tester, quantity)
    if values is None:
        return Expected(None, "it cannot be evaluated as linear in the unknowns", None)
    if not determined(tester, values):
        return Expected(None, "the equations of the scene do not determine it", False)
    rows = None
    deadline = None  # unbound if an outer deadline passes as the step's is set
    try:
        with step_limit(SOLVE_SECONDS, "writing out the expected value") as deadline:
            rows = support(tester, values)
            value = solved(tester, quantity, values, rows)
    except OutOfTime as exc:
        if deadline is None or exc.deadline is not deadline:
            raise
        return Expected(None, str(exc), support=rows)
    except (Resample, ZeroDivisionError, ValueError):
        return Expected(None, "the expected value could not be written out", support=rows)
    value = tidy(value)
    if value.has(*NOT_NUMBERS) or not _passes(tester, quantity, value):
        return Expected(None, "the expected value could not be written out", support=rows)
    return Expected(value, support=rows)


def _passes(tester: RankTester, quantity: Row, value: sympy.Expr) -> bool:
    """Whether quantity = value passes the rank test (a guard: it is solved exactly)."""
    try:
        found = tester.membership(tester.row(quantity.expr - value))
    except (TypeError, ValueError, ZeroDivisionError):
        return False
    return found.status in ("in_span", "zero")
