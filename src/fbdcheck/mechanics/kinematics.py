"""Time derivatives and the constraint manifold.

Coordinates are plain symbols: ``x``, its rate ``x'`` and acceleration ``x''``.
The time derivative is the chain rule over them (plus explicit time ``t``).
Constraints are used to eliminate dependent coordinates: after
:class:`Reduction`, every expression is in free coordinates only, so any state
at which it is evaluated satisfies the constraints at position, velocity and
acceleration level (the lesson of WeBWorK: test points must satisfy them).

>>> import sympy
>>> theta, R = coordinate_symbol("theta"), sympy.Symbol("R")
>>> time_derivative(R * sympy.sin(theta), ["theta"])
R*theta'*cos(theta)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import sympy

from ..expressions import as_expr, trig
from ..field import identically_zero
from ..load import Scalar
from .symbols import TIME_SYMBOL, coordinate_symbol

T = TIME_SYMBOL


def vanishes(expr: sympy.Expr) -> bool:
    """Whether an expression is identically zero: at random points of F_p where the field
    represents it faithfully (:func:`~fbdcheck.field.identically_zero`), else structurally
    or after expanding and trigsimp (of the numerator over a common denominator:
    ``(R - r)*a/(R - r) - a`` vanishes)."""
    decided = identically_zero(expr)
    if decided is not None:
        return decided
    expr = sympy.expand(expr)
    if expr == 0:
        return True
    numerator = sympy.expand(sympy.numer(sympy.together(expr)))
    return numerator == 0 or sympy.trigsimp(numerator) == 0


def partial(expr: sympy.Expr, symbol: sympy.Symbol) -> sympy.Expr:
    """∂expr/∂symbol: the sum, product, power and sine/cosine rules directly (sympy's
    ``diff``, for everything else, costs a millisecond a call in its generic machinery).

    >>> x, a = sympy.symbols("x a")
    >>> partial(a * sympy.sin(x) ** 2 + x, x)
    2*a*sin(x)*cos(x) + 1
    """
    if expr == symbol:
        return sympy.Integer(1)
    if symbol not in expr.free_symbols:
        return sympy.Integer(0)
    if expr.is_Add:
        return sympy.Add(*(partial(a, symbol) for a in expr.args))
    if expr.is_Mul:
        args = expr.args
        return sympy.Add(
            *(
                sympy.Mul(*args[:i], partial(a, symbol), *args[i + 1 :])
                for i, a in enumerate(args)
                if symbol in a.free_symbols
            )
        )
    if expr.is_Pow and symbol not in expr.exp.free_symbols:
        base, exponent = expr.args
        return exponent * base ** (exponent - 1) * partial(base, symbol)
    if isinstance(expr, sympy.sin):
        return trig(sympy.cos, expr.args[0]) * partial(expr.args[0], symbol)
    if isinstance(expr, sympy.cos):
        return -trig(sympy.sin, expr.args[0]) * partial(expr.args[0], symbol)
    return sympy.diff(expr, symbol)


def time_derivative(expr: sympy.Expr, coordinates: list[str]) -> sympy.Expr:
    """d/dt of an expression in coordinates, their rates and time (by the symbols it holds:
    a term of a chain of many coordinates is not asked about each of them)."""
    present = expr.free_symbols
    chain = _chain_rule(tuple(coordinates))
    found = sorted((chain[s] for s in present if s in chain), key=lambda link: link[0])
    parts = [partial(expr, T)] if T in present else []
    for _, symbol, rate in found:
        if rate is None:
            raise ValueError(f"cannot differentiate an expression containing {symbol}")
        parts.append(partial(expr, symbol) * rate)
    return sympy.Add(*parts)


@functools.cache
def _chain_rule(
    coordinates: tuple[str, ...],
) -> dict[sympy.Symbol, tuple[int, sympy.Symbol, sympy.Symbol | None]]:
    """Each coordinate symbol's place, itself and its rate: ``x -> x'``, ``x' -> x''``,
    ``x'' -> None`` (no third derivatives)."""
    out = {}
    for i, q in enumerate(coordinates):
        q0, q1, q2 = (coordinate_symbol(q, k) for k in range(3))
        out[q0], out[q1], out[q2] = (3 * i, q0, q1), (3 * i + 1, q1, q2), (3 * i + 2, q2, None)
    return out


@dataclass
class Elimination:
    constraint: int  # index into Reduction.sources
    coordinate: str
    level: str  # "position" or "velocity"


@dataclass
class Reduction:
    """Dependent coordinates (and rates) written in terms of the free ones."""

    coordinates: list[str]
    substitutions: dict[sympy.Symbol, sympy.Expr] = field(default_factory=dict)
    eliminated: list[Elimination] = field(default_factory=list)
    implicit: list[tuple[int, sympy.Expr]] = field(default_factory=list)  # acceleration level
    redundant: list[int] = field(default_factory=list)
    sources: list[Scalar] = field(default_factory=list)  # each index above: a student's
    # constraint, or the contact that gives it
    rates: dict[sympy.Expr, sympy.Expr] = field(default_factory=dict, repr=False)  # per term
    seconds: dict[sympy.Expr, sympy.Expr] = field(default_factory=dict, repr=False)  # per term

    def reduce(self, expr: sympy.Expr) -> sympy.Expr:
        return as_expr(expr).xreplace(self.substitutions) if self.substitutions else expr

    def derivative(self, expr: sympy.Expr) -> sympy.Expr:
        """d/dt on the constraint manifold, term by term: a term shared by several
        expressions (a joint of a chain in every link after it) is differentiated once."""
        return sympy.Add(*(self._rate(t) for t in sympy.Add.make_args(self.reduce(expr))))

    def second_derivative(self, expr: sympy.Expr) -> sympy.Expr:
        """d²/dt² on the constraint manifold, term by term (each term's second derivative
        made once): ``derivative(derivative(expr))`` without summing the rates between.
        It differentiates by the chain rule of :meth:`_rate`: a subclass that changes
        :meth:`derivative` must change this too (misreadings.StillFrames does).

        >>> theta, L = coordinate_symbol("theta"), sympy.Symbol("L")
        >>> Reduction(["theta"]).second_derivative(L * sympy.sin(theta))
        -L*theta'**2*sin(theta) + L*theta''*cos(theta)
        """
        return sympy.Add(*(self._second(t) for t in sympy.Add.make_args(self.reduce(expr))))

    def _second(self, term: sympy.Expr) -> sympy.Expr:
        second = self.seconds.get(term)
        if second is None:
            second = self._turning(term)
            if second is None:
                second = self.derivative(self._rate(term))
            self.seconds[term] = second
        return second

    def _turning(self, term: sympy.Expr) -> sympy.Expr | None:
        """d²/dt² of ``c·sin q`` or ``c·cos q`` (c constant, q a free coordinate) straight
        from the chain rule, ``c·(f'(q)·q'' + f''(q)·q'²)``: the terms of a chain's
        positions, each otherwise four partial derivatives and their products; None for any
        other term."""
        chain = _chain_rule(tuple(self.coordinates))
        factors = term.args if term.is_Mul else (term,)
        turning = [f for f in factors if f.free_symbols & chain.keys() or T in f.free_symbols]
        if len(turning) != 1 or not isinstance(turning[0], (sympy.sin, sympy.cos)):
            return None
        f = turning[0]
        link = chain.get(f.args[0])
        if link is None or link[0] % 3:  # not the sine or cosine of a position coordinate
            return None
        q, rate = link[1], link[2]
        assert rate is not None  # a position coordinate has a rate, and the rate its own
        acceleration = chain[rate][2]
        if self.substitutions.keys() & {q, rate, acceleration}:
            return None
        c = [a for a in factors if a is not f]
        slope = trig(sympy.cos, q) if isinstance(f, sympy.sin) else -trig(sympy.sin, q)
        return sympy.Add(sympy.Mul(*c, slope, acceleration), sympy.Mul(*c, -f, rate**2))

    def _rate(self, term: sympy.Expr) -> sympy.Expr:
        rate = self.rates.get(term)
        if rate is None:
            rate = self.rates[term] = self.reduce(time_derivative(term, self.coordinates))
        return rate

    @property
    def free_accelerations(self) -> list[sympy.Symbol]:
        return [
            coordinate_symbol(q, 2)
            for q in self.coordinates
            if coordinate_symbol(q, 2) not in self.substitutions
        ]

    @property
    def free_positions(self) -> list[str]:
        return [q for q in self.coordinates if coordinate_symbol(q) not in self.substitutions]

    @property
    def independent_constraints(self) -> int:
        return len(self.eliminated) + len(self.implicit)

    def add(self, symbol: sympy.Symbol, value: sympy.Expr) -> None:
        rule = {symbol: value}
        self.rates.clear()
        self.seconds.clear()
        self.substitutions = {k: v.xreplace(rule) for k, v in self.substitutions.items()}
        self.substitutions[symbol] = value


def _linear_solution(expr: sympy.Expr, symbol: sympy.Symbol) -> sympy.Expr | None:
    """``symbol`` from ``expr = 0`` when expr is linear in it with a non-zero coefficient."""
    if symbol not in expr.free_symbols:
        return None
    coefficient = sympy.diff(expr, symbol)
    if symbol in coefficient.free_symbols or vanishes(coefficient):  # no division by a zero
        return None
    rest = expr.xreplace({symbol: 0})
    return -rest / coefficient


def _candidates(source: Scalar, residual: sympy.Expr, symbols: list[sympy.Symbol]):
    """Which symbol to eliminate first: one standing alone on the left, then on the right."""
    lhs, _, rhs = source.text.partition("=")
    lhs, rhs = lhs.strip(), rhs.strip()
    ordered = [s for s in symbols if str(s) == lhs] + [s for s in symbols if str(s) == rhs]
    return ordered + [s for s in symbols if s not in ordered and s in residual.free_symbols]


def reduce_constraints(
    constraints: list[tuple[Scalar, sympy.Expr]], coordinates: list[str]
) -> Reduction:
    """Eliminate one coordinate per constraint where it can be solved for explicitly.

    Position-level constraints are applied first, then velocity-level ones. A
    constraint that is not linear in any coordinate stays *implicit*: it is kept
    as an acceleration-level equation, and the verdicts are told they cannot
    rely on sampling on the manifold.
    """
    red = Reduction(coordinates, sources=[s for s, _ in constraints])
    levels = [(i, s, r) for i, (s, r) in enumerate(constraints)]
    is_velocity = {
        i: any(coordinate_symbol(q, 1) in r.free_symbols for q in coordinates) for i, _, r in levels
    }
    for level in ("position", "velocity"):
        order = 0 if level == "position" else 1
        for i, source, residual in levels:
            if is_velocity[i] != (level == "velocity"):
                continue
            g = red.reduce(residual)
            if g == 0 or vanishes(g):  # e.g. a curved contact's second, dependent row
                red.redundant.append(i)
                continue
            free = [
                coordinate_symbol(q, order)
                for q in coordinates
                if coordinate_symbol(q, order) not in red.substitutions
            ]
            for symbol in _candidates(source, g, free):
                value = _linear_solution(g, symbol)
                if value is None:
                    continue
                name = str(symbol).rstrip("'")
                red.add(symbol, value)
                if order == 0:
                    rate = red.reduce(time_derivative(value, coordinates))
                    red.add(coordinate_symbol(name, 1), rate)
                    red.add(coordinate_symbol(name, 2), red.derivative(rate))
                else:
                    red.add(coordinate_symbol(name, 2), red.derivative(value))
                red.eliminated.append(Elimination(i, name, level))
                break
            else:
                accel = time_derivative(g, coordinates)
                if level == "position":
                    accel = time_derivative(red.reduce(accel), coordinates)
                red.implicit.append((i, red.reduce(accel)))
    return red
