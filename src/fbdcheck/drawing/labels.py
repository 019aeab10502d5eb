"""What a teacher writes next to an arrow: the force's symbol, not its key's name.

An unknown reaction is labelled by its unknown (``N``, ``F``, ``Ox`` as O with a
subscript x, ``T1`` as T₁); a known force by its magnitude in the scene's symbols
(``m·g`` for a weight, whichever axes its components are written along), factors in
the order of ``given:``; the key's name only where neither is short. Greek names are
written as letters (``mu*N`` is μ·N).

>>> import sympy
>>> m, g, beta = sympy.symbols("m g beta", positive=True)
>>> magnitude_text((m * g * sympy.sin(beta), -m * g * sympy.cos(beta)), ["m", "g"]).plain
'm·g'
>>> symbol_of("Ox").plain, symbol_of("T1").plain, symbol_of("F_AB").plain, symbol_of("mu").plain
('O_x', 'T_1', 'F_AB', 'μ')
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import sympy

from ..deadline import checkpoint
from ..expressions import as_expr
from ..markup import escape
from ..names import GREEK

LETTERS = {name: letter for letter, name in GREEK.items() if letter not in "ϑϕ"}
MOST = 14  # characters: a longer magnitude is labelled by the force's name
SUB_SIZE = 10  # px, a subscript's font size


@dataclass(frozen=True)
class Text:
    """A label as runs of text, each on the baseline or as a subscript."""

    runs: tuple[tuple[str, bool], ...]

    @property
    def plain(self) -> str:
        """``O_x``, ``m·g``: the label as one line of plain text (tests, ``data-label``)."""
        return "".join(f"_{t}" if sub else t for t, sub in self.runs)

    @property
    def width(self) -> float:
        """Its width in characters of the label's font (a subscript counts 0.8)."""
        return sum(len(t) * (0.8 if sub else 1.0) for t, sub in self.runs)

    def svg(self) -> str:
        """The runs as SVG text content, subscripts as lowered ``tspan``s."""
        return "".join(
            f'<tspan baseline-shift="sub" font-size="{SUB_SIZE}">{escape(t)}</tspan>'
            if sub
            else escape(t)
            for t, sub in self.runs
        )

    def __add__(self, other: Text) -> Text:
        return Text(self.runs + other.runs)


def plain(text: str) -> Text:
    return Text(((text, False),))


def symbol_of(name: str) -> Text:
    """A name as a teacher writes it: ``theta`` θ, ``T1`` T₁, ``Ox`` O with subscript x,
    ``NA`` N with subscript A, ``F_AB`` F with subscript AB."""
    base, sub = name, ""
    if "_" in name.strip("_"):
        base, sub = name.split("_", 1)
    elif m := re.fullmatch(r"([A-Za-z]+?)(\d+)", name):
        base, sub = m[1], m[2]
    elif re.fullmatch(r"[A-Z][a-zA-Z]", name):  # Ox, NA: a force named by its point
        base, sub = name[0], name[1]
    base = LETTERS.get(base, base)
    sub = LETTERS.get(sub, sub)
    return Text(((base, False), (sub, True))) if sub else plain(base)


def expression_text(expr: sympy.Expr, order: Sequence[str]) -> Text | None:
    """A monomial (``g*m``, ``2*T``, ``k*delta``) as ``m·g``, ``2·T``, ``k·δ``, its factors in
    ``order``; None for anything else (a sum, a function)."""
    coefficient, factors = expr.as_coeff_mul()
    if coefficient < 0:
        coefficient = -coefficient
    rank = {name: i for i, name in enumerate(order)}
    parts: list[Text] = [] if coefficient == 1 else [plain(str(coefficient))]
    named = []
    for f in factors:
        base, exponent = f.as_base_exp()
        if not (base.is_Symbol and exponent.is_Integer and exponent > 0):
            return None
        named.append((rank.get(base.name, len(rank)), base.name, int(exponent)))
    for _, name, exponent in sorted(named):
        parts.append(
            symbol_of(name) + (plain(_superscript(exponent)) if exponent > 1 else Text(()))
        )
    if not parts:
        return plain(str(coefficient))
    out = parts[0]
    for p in parts[1:]:
        out = out + plain("·") + p
    return out


def _superscript(n: int) -> str:
    return str(n).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹"))


def magnitude_text(vector: Sequence[sympy.Expr], order: Sequence[str]) -> Text | None:
    """The magnitude of a known force as a short monomial, or None.

    One non-zero component is its own magnitude; otherwise the components' common
    factor is the magnitude when what is left is a unit vector (``m*g*sin(beta)``,
    ``-m*g*cos(beta)``: m·g)."""
    components = [as_expr(c) for c in vector if as_expr(c) != 0]
    checkpoint()
    if len(components) == 1:
        found = expression_text(components[0], order)
    else:
        common = sympy.gcd_terms(sympy.Add(*[abs(c) for c in components]))
        factor = sympy.Mul(*[f for f in sympy.Mul.make_args(common) if not f.is_Add])
        rest = sympy.Add(*[(c / factor) ** 2 for c in components])
        checkpoint()
        if factor == 1 or sympy.simplify(sympy.trigsimp(rest) - 1) != 0:
            return None
        found = expression_text(factor, order)
    if found is None or len(found.plain) > MOST:
        return None
    return found
