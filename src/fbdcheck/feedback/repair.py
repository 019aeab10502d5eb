"""A wrong equation repaired in the student's own terms: their axes, coordinates and signs.

A mistake explains a wrong equation when the equation is a combination
``Σ cᵢ·rᵢ`` of the reference rows with the mistaken row in place. The
multipliers of the body's rows (of every row, for an equation of several bodies: a
system's angular momentum) are found exactly (verdicts.projection); adding
``c·(correct row − mistaken row)`` to the student's equation then gives the
equation they meant, along the direction they projected on, in their
coordinates and with their sign convention — and the term to add, as it reads
in their equation. A repair is offered only if the repaired equation is checked
correct; otherwise the reference equation is shown.

For ``m*x'' = m*g*sin(beta) + F`` with the sign of friction wrong, the repair is
``m*x'' = g*m*sin(beta) - F``, not the reference's ``-F + g*m*sin(beta) = R*m*theta''``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..deadline import OutOfTime, step_limit
from ..mechanics.mistakes import Mistake
from ..mechanics.trig import pythagorean
from ..verdicts import EquationVerdict, Judge
from ..verdicts.projection import Projection, multipliers
from .angles import without_idle_angles
from .wording import has_trig_products

REPAIR_SECONDS = 1.0  # for the multipliers and the check of one repair
MAX_EXTRA_OPS = 12  # a repair may triple the student's equation, plus this many operations


@dataclass(frozen=True)
class Repair:
    """The student's equation with its slips fixed.

    ``lhs``/``rhs`` are their sides with each slip's fix on its side; ``changes`` holds,
    per slip (a pair's two, in order), the side and what was added to it; ``multipliers``
    the reference rows (by index) their equation combines, each with its factor (a
    direction's cosines, their scale).
    """

    lhs: sympy.Expr
    rhs: sympy.Expr
    changes: tuple[tuple[str, sympy.Expr], ...]
    multipliers: dict[int, sympy.Expr]

    @property
    def change(self) -> sympy.Expr:
        """What the first slip's fix added to its side."""
        return self.changes[0][1]


def repair(
    verdict: EquationVerdict, judge: Judge, mistake: Mistake, projection: Projection | None = None
) -> Repair | None:
    """The student's equation with ``mistake`` fixed (a mistake of the reference, a pair of
    them, or one of the ``projection`` of its rows the student wrote), checked correct;
    None if none is found in time."""
    lhs, rhs = verdict.parsed.lhs, verdict.parsed.rhs
    if lhs is None or rhs is None:
        return None
    try:
        with step_limit(REPAIR_SECONDS):
            if projection is not None:
                fix = projection.equation.residual - mistake.residual
                return placed(lhs, rhs, [sympy.expand(fix)], projection.multipliers, judge)
            reference = judge.mech.reference
            edited = {mistake.row: mistake.residual, **mistake.also}
            body = reference[mistake.row].body
            rows = {i: edited.get(i, r.residual) for i, r in enumerate(reference) if r.body == body}
            found = rescaled(lhs - rhs, mistake, rows, judge)
            if found is None:
                found = multipliers(lhs - rhs, rows, judge.prepared)
            if found is None and len(rows) < len(reference):  # the bodies' sum: a system's
                every = {i: edited.get(i, r.residual) for i, r in enumerate(reference)}
                found = multipliers(lhs - rhs, every, judge.prepared)
            if found is None:
                return None
            fixes = [fix_of(part, found, judge) for part in mistake.together or (mistake,)]
            return placed(lhs, rhs, fixes, found, judge)
    except (OutOfTime, ArithmeticError, ValueError, TypeError):
        return None


def rescaled(
    student: sympy.Expr, mistake: Mistake, rows: dict[int, sympy.Expr], judge: Judge
) -> dict[int, sympy.Expr] | None:
    """The common case without solving: the student's equation *is* the mistaken equation
    rescaled (one row, no others edited) — its factor is the ratio of one coefficient."""
    if mistake.also:
        return None
    edited = mistake.residual
    reduced = judge.prepare(edited, instant=False)[0]
    mine = judge.prepare(student, instant=False)[0]
    for atom in [*judge.unknowns, *judge.accelerations]:
        theirs = sympy.expand(reduced).coeff(atom)
        if theirs != 0:
            factor = sympy.cancel(sympy.expand(mine).coeff(atom) / theirs)
            if factor != 0 and judge.tester.is_zero(sympy.expand(mine - factor * reduced)):
                return {i: (factor if i == mistake.row else sympy.Integer(0)) for i in rows}
            return None
    return None


def fix_of(part: Mistake, found: dict[int, sympy.Expr], judge: Judge) -> sympy.Expr:
    """What fixing one slip adds to the student's lhs − rhs: ``Σ cⱼ·(rⱼ − edited rⱼ)``."""
    reference = judge.mech.reference
    edited = {part.row: part.residual, **part.also}
    right = {j: r.residual for j, r in enumerate(reference)}
    right[part.row] += sum((right[k] for k in part.system), sympy.Integer(0))  # a sum's slip
    return sympy.expand(
        sum(
            (
                found[j] * as_named(part, right[j] - e, judge)
                for j, e in edited.items()
                if j in found
            ),
            sympy.Integer(0),
        )
    )


def as_named(part: Mistake, change: sympy.Expr, judge: Judge) -> sympy.Expr:
    """What fixing a term left out adds to its row, as the mistake names the term (a 3D
    parallel-axis part in the student's speeds, not in the angles' rates): ``±correct`` where
    that is the change, else the change as derived."""
    if part.written is not None or part.correct is None or part.also:
        return change
    for named in (part.correct, -part.correct):
        if judge.tester.is_zero(judge.prepare(change - named, instant=False)[0]):
            return named
    return change


def placed(
    lhs: sympy.Expr,
    rhs: sympy.Expr,
    fixes: list[sympy.Expr],
    found: dict[int, sympy.Expr],
    judge: Judge,
) -> Repair | None:
    """``lhs - rhs + Σ fixes`` written as the student's equation, each fix on one side: the
    side that alone shares most of its unknowns and coordinates (a sign slip cancels where
    its term stands; the given constants m, g, L are everywhere), else the side of its
    kind — inertia with the accelerations, forces on the other."""
    if sympy.expand(sum(fixes, sympy.Integer(0))) == 0:
        return None
    changes = []
    for fix in fixes:
        side = side_for(fix, lhs, rhs, judge)
        changes.append((side, fix if side == "lhs" else -fix))
    new_lhs = fixed_side(lhs, [c for side, c in changes if side == "lhs"])
    new_rhs = fixed_side(rhs, [c for side, c in changes if side == "rhs"])
    givens = {g for g in judge.mech.model.given.values() if g.is_positive}  # never zero
    scale = [c for c in found.values() if c != 0]  # their equation's multiple of the rows
    extra = new_factor(new_lhs, new_rhs, lhs, rhs, scale, givens)
    if extra != 1:
        new_lhs, new_rhs = sympy.expand(new_lhs / extra), sympy.expand(new_rhs / extra)
        changes = [(side, sympy.expand(c / extra)) for side, c in changes]
    if sympy.count_ops(new_lhs - new_rhs) > 3 * sympy.count_ops(lhs - rhs) + MAX_EXTRA_OPS:
        return None  # no longer the student's equation: the reference reads better
    if judge.membership(new_lhs - new_rhs).status != "in_span":
        return None
    return Repair(new_lhs, new_rhs, tuple(changes), found)


def new_factor(
    new_lhs: sympy.Expr,
    new_rhs: sympy.Expr,
    lhs: sympy.Expr,
    rhs: sympy.Expr,
    scale: list[sympy.Expr],
    givens: set[sympy.Symbol],
) -> sympy.Expr:
    """The factor of given constants to take out of the repaired sides: the student's scale
    (in every multiplier of the reference rows their equation combines, ``scale``), that
    every term of both sides now has and that the student's own sides did not share: their
    scale put e on the velocities after an impact, ``e*(u2 - u1) = v1 - v2``, and the
    repair in that scale reads ``-e*u1 + e*u2 = e^2*v1 - e^2*v2``; it is ``-u1 + u2 =
    e*v1 - e*v2``. A factor they wrote on both sides (``m*x'' = m*g``), or one their
    equation holds in the diagram's own scale (``m1*y1'' = -m1*g + T``, T left out: the
    repair keeps ``m1*y1'' = -g*m1``), is theirs. The givens are positive: never zero.

    >>> e, u, v, m, g, x, T = sympy.symbols("e u v m g x T", positive=True)
    >>> new_factor(e*u, e**2*v, e*u, v, [e], {e, m, g})
    e
    >>> new_factor(m*x, m*g, m*x, m*g + m*x, [m], {e, m, g})
    1
    >>> new_factor(m*x, -m*g, m*x, -m*g + T, [1], {e, m, g})
    1
    """
    new = _shared_powers([new_lhs, new_rhs], givens)
    old = _shared_powers([lhs, rhs], givens)
    theirs = _shared_powers(scale, givens)
    return sympy.Mul(
        *(
            b ** min(k - old.get(b, 0), theirs[b])
            for b, k in new.items()
            if b in theirs and k > old.get(b, 0)
        )
    )


def _shared_powers(sides: list[sympy.Expr], givens: set[sympy.Symbol]) -> dict[sympy.Symbol, int]:
    """The power of each given symbol that every term of the sides has (a side that is zero
    has no terms: ``m*L^2/3*theta'' = 0`` shares m·L² however its repair reads)."""
    terms = [t for side in sides for t in sympy.Add.make_args(sympy.expand(side)) if t != 0]
    if not terms:
        return {}
    shared: dict[sympy.Symbol, int] | None = None
    for t in terms:
        powers = {
            b: int(k)
            for b, k in t.as_powers_dict().items()
            if b in givens and k.is_Integer and k > 0
        }
        shared = (
            powers
            if shared is None
            else {b: min(k, powers[b]) for b, k in shared.items() if b in powers}
        )
        if not shared:
            return {}
    return shared or {}


def side_for(fix: sympy.Expr, lhs: sympy.Expr, rhs: sympy.Expr, judge: Judge) -> str:
    """The side of the student's equation a fix belongs on (see :func:`placed`)."""
    speeds = set(judge.mech.model.speeds)  # w1 and w1': a rate and an acceleration
    accelerations = set(judge.accelerations) | {s for s in speeds if str(s).endswith("'")}
    symbols = tidy_sum(fix).free_symbols - set(judge.mech.model.given.values())
    moving = bool(symbols & accelerations or rates(fix) or symbols & speeds)

    def score(side: str) -> tuple[int, int, bool]:
        expr, other = (lhs, rhs) if side == "lhs" else (rhs, lhs)
        shared = len(symbols & (expr.free_symbols - other.free_symbols))
        added = fix if side == "lhs" else -fix
        return cancelled(expr, added), shared, bool(expr.free_symbols & accelerations) == moving

    return max(("rhs", "lhs"), key=score)


def cancelled(side: sympy.Expr, fix: sympy.Expr) -> int:
    """How many terms adding the fix to a side takes away (two where it cancels a term the
    side holds, one where it merges with one): a term written where none belongs (a weight
    in an impulse equation) is taken out where it stands.

    >>> P, m, g = sympy.symbols("P m g")
    >>> cancelled(P - m*g, m*g), cancelled(P, m*g), cancelled(-P, 2*P)
    (2, 0, 1)
    """
    return _terms(side) + _terms(fix) - _terms(side + fix)


def _terms(expr: sympy.Expr) -> int:
    expanded = sympy.expand(expr)
    return 0 if expanded == 0 else len(sympy.Add.make_args(expanded))


def fixed_side(side: sympy.Expr, changes: list[sympy.Expr]) -> sympy.Expr:
    """A side with its fixes: as the student wrote it where each fix only merges with or
    cancels terms written there (``m*x'' - c*x' + k*(x - l0)`` + ``2*c*x'`` keeps
    ``k*(x - l0)``), else tidied (:func:`tidy_sum`).

    >>> x, c, k = sympy.symbols("x c k")
    >>> fixed_side(-c*x + k*(x - 1), [2*c*x]), fixed_side(k*(x - 1), [c*x])
    (c*x + k*(x - 1), c*x + k*x - k)
    """
    if not changes:
        return tidy_sum(side)
    fixed = sympy.Add(side, *changes)
    if (
        side != 0
        and fixed != 0
        and len(sympy.Add.make_args(fixed)) <= len(sympy.Add.make_args(side))
    ):
        return fixed
    return tidy_sum(fixed)


def tidy_sum(expr: sympy.Expr) -> sympy.Expr:
    """A side as a student reads it: expanded, its trigonometry briefly simplified
    (``sin(θ)² + cos(θ)²`` is 1) where that brings in no new angle or root
    (``cos(β) - sin(β)`` stays, not ``√2·cos(β + π/4)``). An angle the side does not
    depend on is taken out first, exactly (:func:`without_idle_angles`): trigsimp, slow
    and cut short by its limit, is left only what really varies with an angle.

    >>> a, b, w = sympy.symbols("a b w")
    >>> tidy_sum(w*sympy.sin(a)**2*sympy.cos(b) + w*sympy.cos(a)**2*sympy.cos(b))
    w*cos(b)
    """
    expr = _cancelled(without_idle_angles(sympy.expand(expr)))
    if not has_trig_products(expr):  # nothing for trigsimp to do (and it is slow)
        return expr
    quick = pythagorean(expr)  # exact, and the same whatever the time: tried first
    if quick is not None:
        quick = sympy.expand(quick)
        if _same_angles(expr, quick) and sympy.count_ops(quick) < sympy.count_ops(expr):
            return quick
    try:
        with step_limit(0.3):
            simpler = sympy.expand(sympy.trigsimp(expr))
    except (OutOfTime, Exception):
        return expr
    return simpler if _same_angles(expr, simpler) else expr


def _cancelled(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` with the terms over a common denominator cancelled, where that is shorter:
    a damper along its spring, ``L0*c*x'/(L0 + x) + c*x*x'/(L0 + x)``, is ``c*x'``.

    >>> c, x, v, L0 = sympy.symbols("c x v L0")
    >>> _cancelled(L0*c*v/(L0 + x) + c*x*v/(L0 + x) + x)
    c*v + x
    """
    if all(sympy.fraction(t)[1].is_number for t in sympy.Add.make_args(expr)):
        return expr
    try:
        combined = sympy.expand(sympy.cancel(sympy.together(expr)))
    except (sympy.PolynomialError, ValueError, TypeError):
        return expr
    return combined if sympy.count_ops(combined) < sympy.count_ops(expr) else expr


def _same_angles(expr: sympy.Expr, simpler: sympy.Expr) -> bool:
    """Whether ``simpler`` brings in no angle and no root ``expr`` does not have."""
    angles = {f.args[0] for f in expr.atoms(sympy.sin, sympy.cos, sympy.tan)}
    new = {f.args[0] for f in simpler.atoms(sympy.sin, sympy.cos, sympy.tan)}
    roots = simpler.atoms(sympy.Pow) - expr.atoms(sympy.Pow)
    return new <= angles and not any(p.exp.is_Rational and not p.exp.is_integer for p in roots)


def rates(expr: sympy.Expr) -> set[sympy.Symbol]:
    """The first-derivative rates in an expression (``theta'``)."""
    return {s for s in expr.free_symbols if str(s).endswith("'") and not str(s).endswith("''")}
