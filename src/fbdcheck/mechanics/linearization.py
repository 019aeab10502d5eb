"""Linearization about an equilibrium: the reference equations to first order in the
coordinates' deviations, their rates and accelerations (``linearize:``, docs/format.md).

The first-order part is carried through an expression as a value and a first-order part
(dual numbers), never expanded: sin q → q, cos q → 1 about q = 0, products of small
quantities dropped. About q = q0 the deviation is q − q0: ``sin(theta)`` about π is
``-(theta - pi)``.

>>> import sympy
>>> from fbdcheck.mechanics.symbols import coordinate_symbol
>>> th, g, L = coordinate_symbol("theta"), *sympy.symbols("g L", positive=True)
>>> about({"theta": sympy.pi}, -g / L * sympy.sin(th))
g*(theta - pi)/L
"""

from __future__ import annotations

from dataclasses import replace

import sympy

from ..deadline import OutOfTime, step_limit
from .model import Parsed
from .newton_euler import ReferenceEquation, Term
from .symbols import coordinate_symbol

Dual = tuple[sympy.Expr, sympy.Expr]  # a value at zero and its first-order part


Resting = dict[sympy.Symbol, sympy.Expr]  # an unknown force -> its value at rest there


def first_order(
    expr: sympy.Expr, coordinates: list[str], resting: Resting | None = None
) -> sympy.Expr | None:
    """``expr`` to first order in the coordinates, their rates and accelerations (all small):
    sin q → q, cos q → 1, products of small quantities dropped. An unknown force with its
    value at rest in ``resting`` is that value plus a small change, so ``Rn*sin(q)`` is
    ``Rn0*q`` and ``Rt*sin(q)`` is 0 where Rt0 = 0 (the change times q is of second order).
    Carried through the expression as value and first-order part (dual numbers), never
    expanded; None where it has no first order at zero (a small quantity in a denominator)."""
    small = {coordinate_symbol(q, k) for q in coordinates for k in range(3)}
    try:
        value, part = _dual(expr, small, resting or {})
    except ZeroDivisionError:
        return None
    return value + part


def about(
    equilibrium: dict[str, sympy.Expr], expr: sympy.Expr, resting: Resting | None = None
) -> sympy.Expr | None:
    """``expr`` to first order about ``equilibrium`` (coordinate -> value), in the
    coordinates themselves (the deviation of q is q − q0); None where it has no first order."""
    coordinates = list(equilibrium)
    shift = {coordinate_symbol(q): coordinate_symbol(q) + v for q, v in equilibrium.items()}
    back = {coordinate_symbol(q): coordinate_symbol(q) - v for q, v in equilibrium.items()}
    small = first_order(expr.xreplace(shift), coordinates, resting)
    return None if small is None else small.xreplace(back)


def resting_forces(
    reference: list[ReferenceEquation],
    coordinates: list[str],
    equilibrium: dict[str, sympy.Expr],
    unknowns: list[sympy.Symbol],
) -> Resting:
    """The unknown forces' values at rest at ``equilibrium``, where the equations at rest
    fix them (a statically indeterminate one is left out: it stays as it is)."""
    rows = [r for r in at_rest(reference, coordinates, equilibrium) if r != 0]
    if not rows or not unknowns:
        return {}
    try:
        with step_limit(EQUILIBRIUM_SECONDS, "the forces at rest"):
            solved = sympy.linsolve(rows, unknowns)
    except (OutOfTime, NotImplementedError, ValueError, TypeError):
        return {}
    if not isinstance(solved, sympy.FiniteSet) or len(solved) != 1:
        return {}
    (values,) = solved
    return {
        u: v for u, v in zip(unknowns, values, strict=True) if not v.free_symbols & set(unknowns)
    }


def linearized_reference(
    reference: list[ReferenceEquation],
    equilibrium: dict[str, sympy.Expr],
    resting: Resting | None = None,
) -> list[ReferenceEquation]:
    """Each reference equation with every term to first order about ``equilibrium`` (a term
    without a first order there is kept whole: its equation cannot be linearized, and a
    student's linear one is judged against the full term), the unknown forces ``resting``
    at their values there plus a small change. Terms that vanish are dropped and so are
    equations that do (0 = 0)."""
    out = []
    for eq in reference:
        terms = []
        for t in eq.terms:
            small = about(equilibrium, t.expr, resting)
            expr = t.expr if small is None else small
            if expr != 0:
                terms.append(Term(t.role, t.name, expr, t.force))
        linear = replace(eq, terms=terms)
        if linear.residual != 0:
            out.append(linear)
    return out


EQUILIBRIUM_SECONDS = 1.0  # for sympy to find a state of rest the scene did not state


def at_rest(
    reference: list[ReferenceEquation], coordinates: list[str], state: dict[str, sympy.Expr]
) -> list[sympy.Expr]:
    """The reference equations with every rate and acceleration zero, at ``state``."""
    still = {coordinate_symbol(q, k): sympy.Integer(0) for q in coordinates for k in (1, 2)}
    here = {coordinate_symbol(q): v for q, v in state.items()}
    return [sympy.expand(eq.residual.xreplace(still).xreplace(here)) for eq in reference]


def is_equilibrium(rows: list[sympy.Expr], unknowns: list[sympy.Symbol]) -> bool:
    """Whether some values of the unknown forces satisfy ``rows`` (linear in them)."""
    rows = [r for r in rows if r != 0]
    if not rows or not unknowns:
        return not rows
    return sympy.linsolve(rows, unknowns) != sympy.EmptySet


def found_equilibrium(
    reference: list[ReferenceEquation],
    coordinates: list[str],
    stated: dict[str, sympy.Expr],
    unknowns: list[sympy.Symbol],
) -> dict[str, sympy.Expr] | None:
    """A state of rest for the coordinates not stated, found by sympy (briefly), the one
    nearest 0 first; None if none is found in time (the stated or zero state is kept)."""
    free = [q for q in coordinates if q not in stated]
    if not free:
        return None
    rows = [r for r in at_rest(reference, coordinates, stated) if r != 0]
    symbols = [coordinate_symbol(q) for q in free]
    try:
        with step_limit(EQUILIBRIUM_SECONDS, "finding an equilibrium"):
            solutions = sympy.solve(rows, [*symbols, *unknowns], dict=True) if rows else []
    except (OutOfTime, NotImplementedError, ValueError, TypeError):
        return None
    for solution in solutions:
        values = [solution.get(s) for s in symbols]
        if all(v is not None and not v.free_symbols & set(unknowns) for v in values):
            return {**stated, **dict(zip(free, values, strict=True))}
    return None


def linearized_equation(
    parsed: Parsed, equilibrium: dict[str, sympy.Expr], resting: Resting | None = None
) -> Parsed:
    """A student's equation to first order about ``equilibrium`` (as it is where it has no
    first order there), the unknown forces as the reference's (``resting``): in a
    ``linearize:`` problem the full equation and its small-motion form are equally right."""
    if parsed.lhs is None or parsed.rhs is None:
        return parsed
    lhs, rhs = about(equilibrium, parsed.lhs, resting), about(equilibrium, parsed.rhs, resting)
    if lhs is None or rhs is None:
        return parsed
    return replace(parsed, lhs=lhs, rhs=rhs)


def _dual(e: sympy.Expr, small: set[sympy.Symbol], resting: Resting) -> Dual:
    """(e at zero, its first-order part) for ``e`` in the ``small`` symbols, each unknown in
    ``resting`` its value there plus a small change."""
    zero = sympy.Integer(0)
    if not e.free_symbols & small and not (resting and e.free_symbols & resting.keys()):
        return e, zero
    if e in small:
        return zero, e
    if e in resting:
        return resting[e], e - resting[e]
    if isinstance(e, sympy.Add):
        parts = [_dual(a, small, resting) for a in e.args]
        return sympy.Add(*(v for v, _ in parts)), sympy.Add(*(d for _, d in parts))
    if isinstance(e, sympy.Mul):
        value, part = sympy.Integer(1), zero
        for a in e.args:
            v, d = _dual(a, small, resting)
            value, part = value * v, value * d + part * v
        return value, part
    if isinstance(e, sympy.Pow) and not e.exp.free_symbols & small:
        v, d = _dual(e.base, small, resting)
        if v == 0 and not (e.exp.is_Integer and e.exp > 0):
            raise ZeroDivisionError  # a negative or fractional power of a small quantity
        return v**e.exp, e.exp * v ** (e.exp - 1) * d
    if isinstance(e, (sympy.sin, sympy.cos)):
        v, d = _dual(e.args[0], small, resting)
        if isinstance(e, sympy.sin):
            return sympy.sin(v), sympy.cos(v) * d
        return sympy.cos(v), -sympy.sin(v) * d
    if isinstance(e, sympy.Function) and len(e.args) == 1:
        v, d = _dual(e.args[0], small, resting)
        x = sympy.Dummy("x")
        return e.func(v), sympy.diff(e.func(x), x).xreplace({x: v}) * d
    raise ZeroDivisionError  # pragma: no cover - nothing else is written in a scene


__all__ = [
    "about",
    "at_rest",
    "first_order",
    "found_equilibrium",
    "is_equilibrium",
    "linearized_equation",
    "linearized_reference",
    "resting_forces",
]
