"""The state a diagram is drawn at: stated values first (``--at``, ``draw:``, the
``instant:``, given ``value:``s), then a generic state that satisfies the constraints.

A coordinate nobody states takes a default that keeps bodies apart — each angle its own
(0.5, 1.1, 0.8, … rad: two rods of a double pendulum are not drawn in one line), each
length its own — and then every position constraint is solved for one coordinate it
has not fixed yet (Newton's method on its value, exact for the linear constraints of
textbook problems), so an Atwood machine's ``y2 = -y1`` is drawn with one block up and
one down. A constraint that cannot be met at the stated values is drawn unmet, with a
note saying so.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from ..expressions import as_expr, coordinate_symbol
from ..mechanics.model import Model
from ..mechanics.symbols import TIME_SYMBOL
from ..names import normalize_name
from .values import _CTX, DrawError, NotDrawable, Real, number, parse_value, short

ANGLE_DEFAULT = 0.5  # rad, for a given angle without a value
LENGTH_DEFAULT = 1.0
COORDINATE_ANGLES = (0.5, 1.1, 0.8, 1.4, 0.3, 1.7)  # rad: the k-th angle coordinate's default
COORDINATE_LENGTHS = (1.3, 1.9, 0.7, 1.6, 0.4, 2.2)  # not 1, the givens': springs stretched
RATE = 0.5  # each coordinate's rate, before the constraints: dampers and slip have a sense
PLACE = 0.4  # an unknown that places a point (a point of application to find)
NEWTON_STEPS = 40


def configuration(
    model: Model, at: Mapping[str, float | str] | None = None, notes: list[str] | None = None
) -> dict[sympy.Symbol, Real]:
    """Numbers for every symbol: ``at`` (``theta=0.3``), ``draw:``, the instant, given
    values, else defaults (0.5 rad for a given angle, 1 for other constants, distinct
    values for the coordinates), with the position constraints solved.

    Every value is finite and of drawable size; a value that is not is a :class:`DrawError`
    naming it. What could not be met goes to ``notes``.
    """
    values: dict[sympy.Symbol, Real] = {TIME_SYMBOL: _CTX.zero}
    scene = model.scene
    for name, symbol in model.given.items():
        unit = scene.given[name].unit
        if symbol in model.given_values:
            try:
                values[symbol] = number(model.given_values[symbol], {})
            except NotDrawable as exc:
                raise DrawError(f"the value of {name}: {exc}") from None
        else:
            angle = unit is not None and unit.text == "rad"
            values[symbol] = _CTX.mpf(ANGLE_DEFAULT if angle else LENGTH_DEFAULT)
    angles = lengths = 0
    for name, c in scene.coordinates.items():
        if c.unit is not None and c.unit.text == "rad":
            default, angles = COORDINATE_ANGLES[angles % len(COORDINATE_ANGLES)], angles + 1
        else:
            default, lengths = COORDINATE_LENGTHS[lengths % len(COORDINATE_LENGTHS)], lengths + 1
        values[coordinate_symbol(name)] = _CTX.mpf(default)
        values[coordinate_symbol(name, 1)] = _CTX.mpf(RATE)
        values[coordinate_symbol(name, 2)] = _CTX.zero
    stated = set()
    for symbol, value in model.instant.items():
        try:
            values[symbol] = number(value, values)
        except NotDrawable as exc:
            raise DrawError(f"instant: {symbol}: {exc}") from None
        stated.add(symbol)
    drawn = {
        k: parse_value(v.text, f"draw: {short(k)}={short(v.text)} (line {v.line})")
        for k, v in scene.draw.items()
    }
    flags = {k: parse_value(v, f"--at {short(k)}={short(v)}") for k, v in (at or {}).items()}
    for written, value in {**drawn, **flags}.items():
        key = normalize_name(written)  # --at θ=0.3 is theta's
        symbol = coordinate_symbol(key) if key in scene.coordinates else None
        symbol = symbol or model.given.get(key)
        if symbol is None:
            raise DrawError(f"--at {written}=…: {written!r} is not a coordinate or a given symbol")
        values[symbol] = value
        stated.add(symbol)
    placing = {s for p in model.points.values() for c in p for s in as_expr(c).free_symbols}
    for u in model.unknowns:  # 0, so an unknown force is drawn by its components alone
        values[u] = _CTX.mpf(PLACE) if u in placing else _CTX.zero
    _meet_constraints(model, values, stated, notes if notes is not None else [])
    return values


def _meet_constraints(model: Model, values: dict, stated: set, notes: list[str]) -> None:
    """Solve each position constraint for the last coordinate in it that is neither
    stated nor fixed by an earlier constraint; the others in it are fixed from then on."""
    fixed = set(stated)
    order = [coordinate_symbol(q) for q in model.coordinates]
    for source, expr in model.constraints:
        symbols = expr.free_symbols
        if any(str(s).endswith("'") for s in symbols):
            continue  # a rate constraint (rolling in 3D): it does not place anything
        free = [q for q in order if q in symbols and q not in fixed]
        try:
            if free and _solved(expr, free[-1], values):
                fixed |= {q for q in order if q in symbols}
                continue
            residual = number(expr, values)
        except (NotDrawable, ZeroDivisionError):
            residual = None
        if residual is None or abs(residual) > 1e-9:
            notes.append(f"drawn without meeting the constraint {short(source.text)}")
    _meet_rates(model, values, stated)


def _meet_rates(model: Model, values: dict, stated: set) -> None:
    """The rates made to satisfy each constraint's rate form (ġ = Σ ∂g/∂q·q' = 0, or the
    constraint itself when it is one of rates), each solved for the last rate in it not
    fixed yet; a rate that cannot be met is left (only dampers and slip use them)."""
    fixed = {s for s in stated if str(s).endswith("'")}
    order = [coordinate_symbol(q, 1) for q in model.coordinates]
    for _, expr in model.constraints:
        rates = (
            expr
            if any(str(s).endswith("'") for s in expr.free_symbols)
            else sum(
                sympy.diff(expr, coordinate_symbol(q)) * coordinate_symbol(q, 1)
                for q in model.coordinates
            )
        )
        symbols = as_expr(rates).free_symbols
        free = [r for r in order if r in symbols and r not in fixed]
        try:
            if free and _solved(as_expr(rates), free[-1], values):
                fixed |= {r for r in order if r in symbols}
        except (NotDrawable, ZeroDivisionError):
            continue


def _solved(expr: sympy.Expr, q: sympy.Symbol, values: dict) -> bool:
    """Newton's method for ``expr = 0`` in ``q`` from its current value (in ``values``)."""
    slope = sympy.diff(expr, q)
    x = values[q]
    for _ in range(NEWTON_STEPS):
        f = number(expr, {**values, q: x})
        if abs(f) <= 1e-20:
            values[q] = x
            return True
        d = number(slope, {**values, q: x})
        if not d:
            return False
        x = x - f / d
    return False
