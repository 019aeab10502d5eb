"""Trigonometric rational functions tidied exactly and quickly, without trigsimp's search.

A factor solved from a linear system of a scene's rows is a rational function of the
sines and cosines of its angles: ``(2*mu*sin(b) - cos(b))/(sin(b)**2 + cos(b)**2)``.
trigsimp finds ``2*mu*sin(b) - cos(b)``, but cold it takes 0.05–0.7 s a factor, so a step
limit cut a new instructor's incline short on some runs and not others. Here the sines and
cosines of sums are expanded, each sin²x + cos²x = 1 is used to reduce the numerator and
the denominator (in the sine or in the cosine, whichever is shorter), and what is left is
cancelled: the same value, in polynomial time.

>>> b, mu = sympy.symbols("beta mu")
>>> pythagorean((2*mu*sympy.sin(b) - sympy.cos(b))/(sympy.sin(b)**2 + sympy.cos(b)**2))
2*mu*sin(beta) - cos(beta)
"""

from __future__ import annotations

import sympy


def pythagorean(expr: sympy.Expr) -> sympy.Expr | None:
    """``expr`` with sin²x + cos²x = 1 used and cancelled, factored; None where it is no
    rational function of sines and cosines (a root, an exponential of an angle)."""
    try:
        return _pythagorean(expr)
    except (sympy.PolynomialError, sympy.GeneratorsNeeded, ValueError, TypeError):
        return None


def _pythagorean(expr: sympy.Expr) -> sympy.Expr | None:
    expanded = sympy.expand_trig(expr)
    angles = sorted(
        {f.args[0] for f in expanded.atoms(sympy.sin, sympy.cos)}, key=sympy.default_sort_key
    )
    sines = {x: sympy.Dummy(f"s_{x}") for x in angles}
    cosines = {x: sympy.Dummy(f"c_{x}") for x in angles}
    rule = {sympy.sin(x): sines[x] for x in angles} | {sympy.cos(x): cosines[x] for x in angles}
    plain = expanded.xreplace(rule)
    if plain.atoms(sympy.Function) or plain.has(sympy.exp, sympy.log):
        return None
    numerator, denominator = sympy.fraction(sympy.cancel(sympy.together(plain)))
    if not all(
        p.is_polynomial(*sines.values(), *cosines.values()) for p in (numerator, denominator)
    ):
        return None
    parts = []
    for p in (numerator, denominator):
        for x in angles:
            s, c = sines[x], cosines[x]
            in_cosine = sympy.rem(p, s**2 + c**2 - 1, s)
            in_sine = sympy.rem(p, s**2 + c**2 - 1, c)
            p = min((in_cosine, in_sine), key=sympy.count_ops)
        parts.append(sympy.expand(p))
    if parts[1] == 0:
        return None
    back = {v: k for k, v in rule.items()}
    return sympy.factor(sympy.cancel(parts[0] / parts[1]).xreplace(back))
