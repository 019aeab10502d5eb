"""The symbol conventions of the mechanics and verdicts stages, in one place.

Every sympy symbol these stages make comes from :func:`symbol`, with the same
assumptions the expression parser gives the names it reads (so a symbol made
here is the very symbol of the student's text):

- a **given** symbol (m, g, R ...) is ``positive=True``;
- an **unknown** force component is ``real=True``;
- a **coordinate** is time-dependent, written as plain symbols for it and its
  rates, ``theta``, ``theta'``, ``theta''``, each ``real=True``;
- **time** ``t`` is ``real=True``.

>>> symbol("m", Role.GIVEN).is_positive, symbol("theta", Role.COORDINATE, 2)
(True, theta'')
"""

from __future__ import annotations

from enum import Enum

import sympy

from ..expressions import ASSUMPTIONS as PARSED
from ..expressions import TIME
from ..expressions import coordinate_symbol as _parsed_coordinate
from ..expressions import symbol_of_kind as _parsed_symbol


class Role(Enum):
    """What a name stands for in a scene."""

    GIVEN = "given"
    UNKNOWN = "unknown"
    COORDINATE = "coordinate"
    TIME = "time"


ASSUMPTIONS: dict[Role, dict[str, bool]] = {role: PARSED[role.value] for role in Role}
"""The parser's conventions (:data:`fbdcheck.expressions.ASSUMPTIONS`), by role."""


def symbol(name: str, role: Role, order: int = 0) -> sympy.Symbol:
    """The symbol of ``name`` in its role; ``order`` counts the primes of a coordinate's rate."""
    if role is Role.COORDINATE:
        return _parsed_coordinate(name, order)  # the parser's own: x, x', x''
    if order:
        raise ValueError(f"only a coordinate has rates, not the {role.value} {name!r}")
    return _parsed_symbol(name, role.value)  # the parser's own, made once


def given_symbol(name: str) -> sympy.Symbol:
    """A given quantity (mass, length, g ...): positive."""
    return symbol(name, Role.GIVEN)


def unknown_symbol(name: str) -> sympy.Symbol:
    """An unknown force component: real."""
    return symbol(name, Role.UNKNOWN)


def coordinate_symbol(name: str, order: int = 0) -> sympy.Symbol:
    """A coordinate (``order`` 0), its rate (1) or its acceleration (2): real."""
    return symbol(name, Role.COORDINATE, order)


TIME_SYMBOL = symbol(TIME, Role.TIME)
