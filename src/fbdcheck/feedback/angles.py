"""Angles an expression does not depend on, taken out exactly: a term in a body's speeds,
taken along an axis, holds the Euler angles only through sin² + cos², and trigsimp — slow,
and cut short by its time limit — need not be asked to see it.

>>> q, w = sympy.symbols("q w")
>>> without_idle_angles(sympy.expand(w * (sympy.sin(q) ** 2 + sympy.cos(q) ** 2)))
w
"""

from __future__ import annotations

import sympy

from ..field import identically_zero


def without_idle_angles(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` (expanded) with each angle it does not depend on set to 0 — where its
    derivative by the angle is identically zero (tested in the field) and the expression is
    defined there: the Euler angles of a term in the body's speeds, left over from taking
    it along an axis, go, and the term reads as in the speeds.

    >>> q, b, w = sympy.symbols("q b w")
    >>> without_idle_angles(w*sympy.sin(q)**2 + w*sympy.cos(q)**2 + sympy.sin(b))
    w + sin(b)
    >>> without_idle_angles(w*sympy.sin(q)**2 + sympy.sin(q))  # q is not idle
    w*sin(q)**2 + sin(q)
    """
    trig = (sympy.sin, sympy.cos, sympy.tan)
    angles = {s for f in expr.atoms(*trig) for s in f.args[0].free_symbols}
    for angle in sorted(angles, key=str):  # in one order: the same side, the same result
        if not meromorphic_in(expr, angle):
            continue  # atan2(sin q, cos q) − q: derivative 0, but a jump of 2π at q = π
        if identically_zero(sympy.diff(expr, angle)) is not True:
            continue
        at_zero = sympy.expand(expr.xreplace({angle: sympy.Integer(0)}))
        if not at_zero.has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo):
            expr = at_zero
    return expr


_ENTIRE = (sympy.sin, sympy.cos, sympy.tan, sympy.exp)  # meromorphic: no branch, no jump


def meromorphic_in(expr: sympy.Expr, symbol: sympy.Symbol) -> bool:
    """Whether ``expr`` is made of ``symbol`` by sums, products, integer powers, sin, cos,
    tan and exp only: a meromorphic function of it, so that a derivative identically zero
    makes it the same constant wherever it is defined (not so through atan2, log, sqrt,
    abs: each has branches or a kink).

    >>> q = sympy.Symbol("q")
    >>> meromorphic_in(sympy.sin(q)**2 / sympy.cos(q) + q, q)
    True
    >>> meromorphic_in(sympy.atan2(sympy.sin(q), sympy.cos(q)), q)
    False
    """
    if symbol not in expr.free_symbols:
        return True
    if expr.is_Symbol or expr.is_Add or expr.is_Mul or isinstance(expr, _ENTIRE):
        return all(meromorphic_in(a, symbol) for a in expr.args)
    if expr.is_Pow:
        return expr.exp.is_Integer and meromorphic_in(expr.base, symbol)
    return False
