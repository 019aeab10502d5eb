"""Numbers and names as the student wrote them: ``9.81`` in feedback, not ``981/100``;
``θ''`` where they wrote θ, not ``theta''``; ``Ff`` where the key calls their friction ``F``.

Exact arithmetic reads ``9.81`` as 981/100; a message should give it back as
written. :func:`decimals_of` collects the decimal literals of a scene's text,
and within :func:`written_as` :func:`~fbdcheck.feedback.wording.show` prints
those rationals (and their multiples' coefficients) as the decimals they were.

>>> import sympy
>>> with written_as({sympy.Rational(981, 100): "9.81"}):
...     print(show_number(sympy.Rational(-981, 100)))
-9.81
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar

import sympy

from ..expressions import ExpressionError, parse_number, tokenize
from ..load import Scalar
from ..names import respelt

Written = dict[sympy.Rational, str]
Names = dict[str, str]  # a name spelt out (``theta``) -> as written (``θ``)

WRITTEN: ContextVar[Written | Callable[[], Written] | None] = ContextVar(
    "written decimals", default=None
)
NAMES: ContextVar[Names | Callable[[], Names] | None] = ContextVar("written names", default=None)
NAMED: ContextVar[dict[sympy.Symbol, sympy.Expr] | None] = ContextVar("names", default=None)


@contextmanager
def written_as(
    decimals: Written | Callable[[], Written], names: Names | Callable[[], Names] | None = None
) -> Iterator[None]:
    """Within: :func:`show_number` prints these rationals as the decimals written, and
    :func:`written_name` these names as written.

    Either may be a function that finds them: it is called once, when feedback first
    shows a number (a correct file never needs one) or a name.

    >>> with written_as({}, {"theta": "θ"}):
    ...     written_name("theta''"), written_name("Ox")
    ("θ''", 'Ox')
    """
    token, named = WRITTEN.set(decimals), NAMES.set(names)
    try:
        yield
    finally:
        WRITTEN.reset(token)
        NAMES.reset(named)


def _names() -> Names:
    names = NAMES.get()
    if callable(names):
        names = names()
        NAMES.set(names)  # within the same context: found once
    return names or {}


def written_name(name: str) -> str:
    """A name (a coordinate's rate too: ``theta'``) as the student wrote it (``θ'``)."""
    names = _names()
    if not names:
        return name
    base = name.rstrip("'")
    written = names.get(base)
    return name if written is None else written + name[len(base) :]


def as_declared(text: str) -> str:
    """A sentence with every whole name in it as the student declared it: the labels that
    mechanics builds (``weight of rho``, ``rho: forces along x``) and any name in prose
    (:func:`~fbdcheck.names.respelt`).

    >>> with written_as({}, {"rho": "ρ"}):
    ...     as_declared("weight of rho")
    'weight of ρ'
    """
    return respelt(text, _names())


def names_of(scene: object) -> Names:
    """The names a scene declares otherwise than spelt out (in Greek), as declared:
    ``{"theta": "θ"}`` for ``coordinates: {θ: rad}`` (a title's θ is no name)."""
    out: Names = {}
    for scalar in scalars(scene):
        if scalar.written:  # a name the scene spelt out, where it is declared or referred to
            out.setdefault(scalar.text.rstrip("'"), scalar.written.rstrip("'"))
    return out


def _written() -> Written:
    decimals = WRITTEN.get()
    if callable(decimals):
        decimals = decimals()
        WRITTEN.set(decimals)  # within the same context: found once
    return decimals or {}


def decimals_written() -> list[sympy.Rational]:
    """The decimals written in the scene being worded (none outside :func:`written_as`)."""
    return list(_written())


def show_number(number: sympy.Rational) -> str | None:
    """The decimal a rational was written as (``-9.81``), or None if it was not one."""
    text = _written().get(abs(number))
    if text is None:
        return None
    return f"-{text}" if number < 0 else text


_DECIMAL = re.compile(r"\d[.eE]|\.\d")  # where a literal may be a decimal


def decimals_of(scene: object) -> Written:
    """The decimal literals in every expression of a scene, by value: ``{981/100: "9.81"}``
    (a value written two ways keeps the first; integers are not decimals)."""
    out: Written = {}
    for text in texts(scene):
        if not _DECIMAL.search(text):
            continue
        try:
            tokens = tokenize(text)
        except ExpressionError:
            continue
        for t in tokens:
            if t.kind == "number" and not t.text.isdigit():
                value = parse_number(t.text)
                if not value.is_integer:
                    out.setdefault(value, t.text)
    return out


def texts(node: object) -> Iterator[str]:
    """The text of every scalar in a scene (its dataclasses, mappings and sequences)."""
    return (s.text for s in scalars(node))


def scalars(node: object, depth: int = 0) -> Iterator[Scalar]:
    """Every scalar in a scene: its dataclasses, mappings (keys too) and sequences."""
    if depth > 12:
        return
    if isinstance(node, Scalar):
        yield node
    elif dataclasses.is_dataclass(node) and not isinstance(node, type):
        for f in dataclasses.fields(node):
            yield from scalars(getattr(node, f.name), depth + 1)
    elif isinstance(node, dict):
        for key, value in node.items():
            yield from scalars(key, depth + 1)
            yield from scalars(value, depth + 1)
    elif isinstance(node, list | tuple):
        for item in node:
            yield from scalars(item, depth + 1)


@contextmanager
def named_as(renaming: dict[sympy.Symbol, sympy.Expr]) -> Iterator[None]:
    """Within: what is shown is in the student's unknowns, given their renaming into the
    key's (``{Ff: F}`` or ``{Ff: -F}``); a key's unknown that is no ± one of theirs stays."""
    back: dict[sympy.Symbol, sympy.Expr] = {}
    for theirs, keys in renaming.items():
        sign, symbol = (-1, -keys) if keys.could_extract_minus_sign() else (1, keys)
        if isinstance(symbol, sympy.Symbol):
            back[symbol] = sign * theirs
    token = NAMED.set(back)
    try:
        yield
    finally:
        NAMED.reset(token)


def in_students_names(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` with the key's unknowns written as the student's (see :func:`named_as`)."""
    back = NAMED.get()
    return expr.xreplace(back) if back and hasattr(expr, "xreplace") else expr
