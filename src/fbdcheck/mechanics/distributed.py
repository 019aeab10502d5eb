"""A distributed load's resultant and its line of action, by integration.

A load along the segment from A to B has force per unit length q(s), a polynomial in s,
the distance from A (0 ≤ s ≤ ℓ = |AB|). Its resultant is R = ∫₀ℓ q ds and, for a load of
one direction (q = f(s)·d), it acts at the centroid of f: s̄ = ∫ s·f ds / ∫ f ds along AB
— so its moment about any point P is (A + s̄·u − P) × R, the same as ∫ (r(s) − P) × q ds.

>>> import sympy
>>> w, L, s = sympy.symbols("w L s", positive=True)
>>> R, centroid = resultant((0, -w * s / L), s, (0, 0), (L, 0))
>>> R, centroid
((0, -L*w/2), (2*L/3, 0))
"""

from __future__ import annotations

import sympy

from .vectors import Vector, squared_length, sub

MAX_DEGREE = 12  # of q(s): a polynomial of a textbook load is of degree 0 to 3


class NotALoad(ValueError):
    """The load cannot be integrated as given; the message says why."""


def resultant(q: Vector, s: sympy.Symbol, start: Vector, end: Vector) -> tuple[Vector, Vector]:
    """The resultant of ``q(s)`` along start→end and the point where it acts."""
    d = sub(end, start)
    length = sympy.sqrt(squared_length(d))
    polys = []
    for component in q:
        try:
            poly = sympy.Poly(component, s)
        except sympy.PolynomialError as exc:
            raise NotALoad("per_length: components are polynomials in s") from exc
        if poly.degree() > MAX_DEGREE:
            raise NotALoad(f"per_length: a polynomial in s of degree at most {MAX_DEGREE}")
        polys.append(poly)
    total = [_integral(p, length) for p in polys]
    if all(t == 0 for t in total):
        raise NotALoad("the load's resultant is zero: give it as two loads of one sign each")
    k = next(i for i, t in enumerate(total) if t != 0)
    for p in polys:  # one direction: every component a constant multiple of the k-th
        if sympy.cancel(p.as_expr() * total[k] - polys[k].as_expr() * _integral(p, length)) != 0:
            raise NotALoad("per_length: keeps one direction (components in a fixed ratio)")
    moment = _integral(sympy.Poly(s, s) * polys[k], length)
    along = sympy.cancel(moment / (total[k] * length))  # s̄/ℓ
    centroid = tuple(a + along * di for a, di in zip(start, d, strict=True))
    return tuple(total), centroid


def _integral(p: sympy.Poly, length: sympy.Expr) -> sympy.Expr:
    antiderivative = p.integrate()
    return sympy.expand(antiderivative.as_expr().subs(antiderivative.gens[0], length))


__all__ = ["MAX_DEGREE", "NotALoad", "resultant"]
