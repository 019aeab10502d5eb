"""Dimensions: units of the given symbols and coordinates, and term-by-term checks.

A dimension is a vector of exponents of mass, length and time (radians count
as 1). Units are read from ``given:`` and ``coordinates:`` (docs/design.md §3) by a
small grammar — products and quotients of ``kg m s rad N J W Pa Hz`` and ``1``
with integer powers — never by evaluating the text. Unknown force components
take their dimension from the force vectors they appear in (newtons; N·m in
couples), so ``N`` and ``F`` need no units.

>>> str(parse_unit("N*s/m"))
'kg/s'
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

import sympy

from ..expressions import as_expr
from ..load import Scalar, SourceError
from .kinematics import partial
from .model import Model
from .symbols import TIME_SYMBOL, coordinate_symbol

UNITS = {  # name -> (M, L, T)
    "1": (0, 0, 0),
    "rad": (0, 0, 0),
    "kg": (1, 0, 0),
    "m": (0, 1, 0),
    "s": (0, 0, 1),
    "N": (1, 1, -2),
    "J": (1, 2, -2),
    "W": (1, 2, -3),
    "Pa": (1, -1, -2),
    "Hz": (0, 0, -1),
}
NAMED = {(1, 1, -2): "N", (1, 2, -2): "N·m", (0, 1, -2): "m/s²", (0, 1, -1): "m/s"}
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z]+|1)|(?P<op>\*\*|[*/^()])|(?P<int>-?\d+))")


@dataclass(frozen=True)
class Dimension:
    """Exponents of kg, m and s: ``Dimension(1, 1, -2)`` is a force."""

    mass: int = 0
    length: int = 0
    time: int = 0

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(*(a + b for a, b in zip(self, other, strict=True)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(*(a - b for a, b in zip(self, other, strict=True)))

    def __pow__(self, k: int) -> Dimension:
        return Dimension(*(a * k for a in self))

    def __iter__(self):
        return iter((self.mass, self.length, self.time))

    def __str__(self) -> str:
        if not any(self):
            return "dimensionless"
        top = [f"{u}{_power(e)}" for u, e in zip(("kg", "m", "s"), self, strict=True) if e > 0]
        bottom = [f"{u}{_power(-e)}" for u, e in zip(("kg", "m", "s"), self, strict=True) if e < 0]
        text = "·".join(top) or "1"
        if bottom:
            text += "/" + ("·".join(bottom) if len(bottom) == 1 else f"({'·'.join(bottom)})")
        named = NAMED.get(tuple(self))
        return f"{text} ({named})" if named and named != text else text


DIMENSIONLESS = Dimension()
LENGTH = Dimension(0, 1, 0)
TIME = Dimension(0, 0, 1)
FORCE = Dimension(1, 1, -2)
MOMENT = Dimension(1, 2, -2)
VELOCITY = Dimension(0, 1, -1)
RATE = Dimension(0, 0, -1)


def _power(e: int) -> str:
    return "" if e == 1 else str(e).translate(str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻"))


class UnitError(ValueError):
    pass


def parse_unit(text: str) -> Dimension:
    """``kg*m^2``, ``m/s^2``, ``N*s/m``, ``1`` -> a :class:`Dimension`; else :class:`UnitError`."""
    tokens: list[tuple[str, str]] = []  # (kind, text)
    pos = 0
    while pos < len(text.rstrip()):
        match = TOKEN.match(text, pos)
        if match is None:
            raise UnitError(f"unexpected {text[pos:].strip()[:10]!r} in the unit {text!r}")
        kind = match.lastgroup
        assert kind is not None  # each alternative of TOKEN is a named group
        tokens.append((kind, match.group(kind)))
        pos = match.end()
    if not tokens:
        raise UnitError("empty unit")
    at = 0

    def factor() -> Dimension:
        nonlocal at
        if at >= len(tokens):
            raise UnitError(f"the unit {text!r} ends too early")
        kind, value = tokens[at]
        at += 1
        if kind == "op" and value == "(":
            inner = product()
            if at >= len(tokens) or tokens[at] != ("op", ")"):
                raise UnitError(f"missing ')' in the unit {text!r}")
            at += 1
            base = inner
        elif kind == "name" and value in UNITS:
            base = Dimension(*UNITS[value])
        elif kind == "int" and value == "1":
            base = DIMENSIONLESS
        else:
            known = ", ".join(k for k in UNITS if k != "1")
            raise UnitError(f"unknown unit {value!r} in {text!r}; units are {known} (or 1)")
        if at < len(tokens) and tokens[at] in (("op", "^"), ("op", "**")):
            if at + 1 >= len(tokens) or tokens[at + 1][0] != "int":
                raise UnitError(f"a power in the unit {text!r} must be an integer")
            base = base ** int(tokens[at + 1][1])
            at += 2
        return base

    def product() -> Dimension:
        nonlocal at
        out = factor()
        while at < len(tokens) and tokens[at] in (("op", "*"), ("op", "/")):
            op = tokens[at][1]
            at += 1
            out = out * factor() if op == "*" else out / factor()
        return out

    result = product()
    if at != len(tokens):
        kind, value = tokens[at]
        after = tokens[at - 1] if at else None
        hint = ""
        if kind == "int" and after is not None and after[0] == "name":  # m/s2
            hint = f" (a power is written with ^: {after[1]}^{value})"
        raise UnitError(f"unexpected {value!r} in the unit {text!r}{hint}")
    return result


@dataclass
class Mismatch:
    """Two terms of one sum (or a function's argument) with different dimensions."""

    first: sympy.Expr
    first_dimension: Dimension
    second: sympy.Expr
    second_dimension: Dimension | None = None  # None: an argument that must be dimensionless

    def __str__(self) -> str:
        from sympy import sstr

        return self.text(lambda e: sstr(e).replace("**", "^"))

    def text(self, show: Callable[[sympy.Expr], str]) -> str:
        """The sentence, each term printed by ``show``."""
        if self.second_dimension is None:
            return (
                f"the argument {show(self.first)} of {show(self.second)} is "
                f"{self.first_dimension}; it must be dimensionless"
            )
        return (
            f"{show(self.first)} is {self.first_dimension} but {show(self.second)} is "
            f"{self.second_dimension}: terms of one equation must have the same dimension"
        )


class Dimensions:
    """The dimension of every symbol of a model that has one stated or implied."""

    def __init__(self, model: Model):
        self.symbols: dict[sympy.Symbol, Dimension] = {TIME_SYMBOL: TIME}
        self.errors: list[SourceError] = []
        self._found: dict[sympy.Expr, Dimension | None] | None = None  # see below
        scene = model.scene
        for name, given in scene.given.items():
            self._declare(model.given[name], given.unit)
        for name, coordinate in scene.coordinates.items():
            if self._declare(coordinate_symbol(name), coordinate.unit):
                d = self.symbols[coordinate_symbol(name)]
                self.symbols[coordinate_symbol(name, 1)] = d / TIME
                self.symbols[coordinate_symbol(name, 2)] = d / TIME**2
        self.in_numbers = self._written_in_numbers(model)
        self._infer_unknowns(model)
        # every symbol's dimension known from here on: each subexpression's is found once
        # (a chain's equations share their links' accelerations)
        self._found = {}

    def _written_in_numbers(self, model: Model) -> bool:
        """Whether the scene states a dimensional quantity by a bare number (``mass: 2``,
        ``vector: [0, -19.62]``, ``stiffness: 100``, an angle ``3*t``). Such a number has the
        dimension its place requires, which the derived equations no longer show (``3`` in
        ``3*t`` is a rate, and differentiation scatters it), so dimensions are then not
        checked. A symbol with the wrong units (``-m*g*L/2`` for a force) is no number: it
        is still reported."""
        dimensional: list[sympy.Expr] = []  # places that need a dimension
        angles: list[sympy.Expr] = []
        for body in model.bodies.values():
            dimensional.append(body.mass)
            if body.inertia is not None:
                dimensional.append(body.inertia)
            if body.inertia_tensor is not None:
                dimensional += list(body.inertia_tensor)
            if body.angle is not None:
                angles.append(body.angle)
        dimensional += [c for f in model.forces if f.kind != "spring" for c in f.vector]
        dimensional += [c for v in model.points.values() for c in v]
        for couple in model.couples:
            m = couple.moment
            dimensional += list(m) if isinstance(m, tuple) else [m]
        for _, chain in model.frame_chain.values():
            angles += [angle for _, angle in chain]
        for spring in model.scene.springs:
            for node in (spring.stiffness, spring.natural_length, spring.damping):
                if node is not None and NUMBER.fullmatch(node.text.strip()):
                    return True
        # each term once (a chain's points share theirs): a bare number, or pi, sqrt(3)
        terms = {t for expr in dimensional for t in sympy.Add.make_args(as_expr(expr))}
        if any(t != 0 and not t.free_symbols for t in terms):
            return True
        for expr in angles:  # a rate written as a number: 3*t
            for term in sympy.Add.make_args(as_expr(expr)):
                coefficient, rest = term.as_coeff_Mul()
                if abs(coefficient) in (0, 1) or not rest.free_symbols:
                    continue
                try:
                    d = self.of(rest)
                except DimensionMismatch:
                    continue
                if d is not None and d != DIMENSIONLESS:
                    return True
        return False

    def _declare(self, symbol: sympy.Symbol, unit: Scalar | None) -> bool:
        if unit is None:
            return False
        try:
            self.symbols[symbol] = parse_unit(unit.text)
        except UnitError as exc:
            self.errors.append(unit.error(str(exc)))
            return False
        return True

    def _infer_unknowns(self, model: Model) -> None:
        """An unknown in a force component is N over its coefficient (N·m in a couple); over
        an impact the forces are impulses (N·s, N·m·s) and an unknown of a velocity after is
        m/s (1/s in an angular velocity) over its coefficient."""
        blow = TIME if model.impact is not None else DIMENSIONLESS  # impulses: × s
        sources = [(c, FORCE * blow) for f in model.forces for c in f.vector]
        for couple in model.couples:
            moments = couple.moment if isinstance(couple.moment, tuple) else (couple.moment,)
            sources += [(c, MOMENT * blow) for c in moments]
        for motion in (model.impact or {}).values():
            sources += [(c, VELOCITY) for c in motion.velocity_after]
            sources.append((motion.omega_after, RATE))
        present = [as_expr(expr).free_symbols for expr, _ in sources]  # once per source
        for u in model.unknowns:
            for (expr, dimension), symbols in zip(sources, present, strict=True):
                if u not in symbols:
                    continue
                coefficient = partial(as_expr(expr), u)
                try:
                    d = self.of(coefficient) if u not in coefficient.free_symbols else None
                except DimensionMismatch:  # reported with the equations it is part of
                    d = None
                if d is not None:
                    self.symbols[u] = dimension / d
                    break

    def of(self, expr: sympy.Expr) -> Dimension | None:
        """The dimension of ``expr``, None if it involves a symbol of unknown dimension.

        Raises :class:`DimensionMismatch` at the first inconsistent sum or argument.
        """
        expr = as_expr(expr)
        found = self._found  # None while the unknowns' dimensions are inferred
        if found is None or expr.is_Atom:
            return self._of(expr)
        if expr not in found:
            found[expr] = self._of(expr)
        return found[expr]

    def _of(self, expr: sympy.Expr) -> Dimension | None:
        if expr.is_Number or expr is sympy.pi or expr.is_NumberSymbol:
            return DIMENSIONLESS
        if expr.is_Symbol:
            return self.symbols.get(expr)
        if expr.is_Add:
            return self.common(list(expr.args))
        if expr.is_Mul:
            out = DIMENSIONLESS
            for a in expr.args:
                d = self.of(a)
                if d is None:
                    return None
                out = out * d
            return out
        if expr.is_Pow:
            base, exponent = expr.args
            d = self.of(base)
            self.dimensionless(exponent, expr)
            if d is None or d == DIMENSIONLESS:
                return d
            if exponent.is_Integer:
                return d ** int(exponent)
            if exponent.is_Rational and all(int(e * exponent) == e * exponent for e in d):
                return Dimension(*(int(e * exponent) for e in d))
            return None
        if isinstance(expr, sympy.Abs):
            return self.of(expr.args[0])
        if isinstance(expr, sympy.atan2):
            self.common(list(expr.args))
            return DIMENSIONLESS
        if isinstance(expr, sympy.Function):
            for a in expr.args:
                self.dimensionless(a, expr)
            return DIMENSIONLESS
        return None

    def common(self, terms: list[sympy.Expr]) -> Dimension | None:
        """The one dimension of some terms; raises DimensionMismatch if two differ."""
        known = None
        complete = True
        for t in terms:
            d = self.of(t)
            if d is None:
                complete = False
            elif known is None:
                known = (t, d)
            elif d != known[1]:
                raise DimensionMismatch(Mismatch(known[0], known[1], t, d))
        return known[1] if known and complete else None

    def dimensionless(self, argument: sympy.Expr, function: sympy.Expr) -> None:
        d = self.of(argument)
        if d is not None and d != DIMENSIONLESS:
            raise DimensionMismatch(Mismatch(argument, d, function))

    def equation(self, lhs: sympy.Expr, rhs: sympy.Expr) -> Mismatch | None:
        """The first dimensional inconsistency of ``lhs = rhs``, term by term, or None
        (always None in a scene written in numbers)."""
        if self.in_numbers:
            return None
        terms = [*sympy.Add.make_args(lhs), *sympy.Add.make_args(rhs)]
        terms = [t for t in terms if t != 0]
        try:
            self.common(terms)
        except DimensionMismatch as exc:
            return exc.mismatch
        return None


class DimensionMismatch(Exception):
    def __init__(self, mismatch: Mismatch):
        super().__init__(str(mismatch))
        self.mismatch = mismatch
