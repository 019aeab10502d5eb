"""Unknown points of application: a normal force whose line of action is itself unknown
(a crate about to tip: where under it does the floor push?).

An unknown ``x`` in a point's position where an unknown force ``N`` acts enters the
moment equations as ``x·N`` — a product of unknowns, which no rank test takes. But it
enters only so: every equation is linear in the unknowns and ``P = N·x`` (the moment of
``N`` about the point x = 0), so ``x`` is replaced by ``P/N`` and the denominators are
cleared (``x = b/2`` becomes ``P = b/2·N``, assuming N ≠ 0). ``P`` is named ``N*x``.

>>> import sympy
>>> x, n, f, b = sympy.symbols("x N F b")
>>> found = locations([n * x - f * b, n - 3], [x, n, f])
>>> found
{x: (N*x, N)}
>>> x.xreplace(substitution(found))
N*x/N
"""

from __future__ import annotations

import sympy

Location = tuple[sympy.Symbol, sympy.Symbol]  # P (standing for N·x) and N


def locations(
    residuals: list[sympy.Expr], unknowns: list[sympy.Symbol], candidates: set | None = None
) -> dict[sympy.Symbol, Location]:
    """Each unknown ``x`` (among ``candidates``, default all) that every residual holds only
    as ``x·N`` for one other unknown ``N``: ``x -> (P, N)``, P the symbol for ``N·x``."""
    pool = [u for u in unknowns if candidates is None or u in candidates]
    found: dict[sympy.Symbol, Location] = {}
    for x in pool:
        partner = None
        for r in residuals:
            if x not in r.free_symbols:
                continue
            coefficient = sympy.expand(sympy.diff(r, x))
            held = coefficient.free_symbols & set(unknowns)
            linear = len(held) == 1 and x not in coefficient.free_symbols
            n = next(iter(held)) if linear else None
            if n is None or (partner is not None and n != partner):
                partner = None
                break
            if sympy.expand(coefficient - sympy.diff(coefficient, n) * n) != 0:
                partner = None  # N·x plus something else of x: not P alone
                break
            partner = n
        if partner is not None:
            found[x] = (sympy.Symbol(f"{partner}*{x}"), partner)
    return found


def substitution(found: dict[sympy.Symbol, Location]) -> dict[sympy.Symbol, sympy.Expr]:
    """x -> P/N for each unknown point of application."""
    return {x: p / n for x, (p, n) in found.items()}


__all__ = ["Location", "locations", "substitution"]
