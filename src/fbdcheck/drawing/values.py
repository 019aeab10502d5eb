"""Numbers for the picture: the configuration it is drawn at, and every expression's value
there in bounded precision and size.

A value that is complex, infinite, undefined or too large is a :class:`NotDrawable` at
once (``exp(exp(exp(100)))`` never starts an endless ``evalf``); a value typed in
``draw:`` or ``--at`` is read exactly, and refused with its name when it is not finite.

>>> import sympy
>>> float(number(sympy.sin(sympy.Symbol("t")) ** 2, {sympy.Symbol("t"): _CTX.mpf(0.5)}))
0.22984884706593015
"""

from __future__ import annotations

import decimal
import math
from typing import Any, TypeAlias

import mpmath
import sympy

from ..deadline import checkpoint
from ..expressions import as_expr

MAX_MAGNITUDE = 1 << 14
"""Numbers are drawn within 2**±16384 (about 1e±4932): larger is "too large to draw",
smaller is zero."""
MAX_EXPONENT = 4900  # decimal exponent of a value typed in draw: or --at
MAX_NODES = 100_000  # distinct sub-expressions evaluated for one number
MAX_NOTES = 5

_CTX = mpmath.MPContext()  # private: the drawing never changes mpmath's global precision
_CTX.prec = 113
Real: TypeAlias = Any  # an mpf of ``_CTX``: 113 bits, an exponent bounded by MAX_MAGNITUDE


class DrawError(ValueError):
    pass


class NotDrawable(DrawError):
    """An expression has no finite real value of drawable size at the configuration."""


def parse_value(value: str | float, where: str) -> Real:
    """A value typed in ``draw:`` or ``--at`` as a number, or a :class:`DrawError` naming it.

    Text is read exactly (``1e400`` stays finite); NaN, infinities and values beyond
    1e±4900 are refused.
    """
    if isinstance(value, str):
        try:
            exact = decimal.Decimal(value.strip())
        except decimal.InvalidOperation:
            raise DrawError(f"{where}: {value.strip()!r} is not a number") from None
        if not exact.is_finite():
            raise DrawError(f"{where} is not a finite number")
        if exact and abs(exact.adjusted()) > MAX_EXPONENT:
            size = "large" if exact.adjusted() > 0 else "small"
            raise DrawError(f"{where} is too {size} to draw (beyond 1e±{MAX_EXPONENT})")
        with decimal.localcontext() as context:
            context.prec = 40  # more digits than drawn; a long mantissa is cut here
            return _CTX.mpf(str(+exact))
    if not isinstance(value, int | float) or not math.isfinite(value):
        raise DrawError(f"{where} is not a finite number")
    return _CTX.mpf(value)


def short(expr: object, most: int = 60) -> str:
    """An expression's text, cut to ``most`` characters for a message."""
    try:
        text = str(expr)
    except ValueError:  # an integer too long to print (Python's 4300-digit limit)
        return "an expression with a number too long to print"
    return text if len(text) <= most else text[: most - 1] + "…"


def number(expr: sympy.Expr | int, values: dict) -> Real:
    """An expression's value at the configuration, in bounded precision and size.

    Evaluated node by node at 113 bits with every intermediate result checked, so the
    work is bounded by the expression's size whatever the numbers (``exp(exp(exp(100)))``
    is "too large to draw" at once, never an endless ``evalf``). Raises
    :class:`NotDrawable` for a value that is complex, infinite, undefined, too large, or
    of an expression too large to evaluate.
    """
    expr = as_expr(expr)
    memo: dict[sympy.Basic, Real] = {}
    try:
        return _value(expr, values, memo)
    except NotDrawable as exc:
        raise NotDrawable(f"{short(expr)} {exc}") from None
    except RecursionError:
        raise NotDrawable(f"{short(expr)} is nested too deeply to evaluate") from None
    except (ArithmeticError, ValueError, TypeError) as exc:
        why = str(exc) or type(exc).__name__
        raise NotDrawable(f"{short(expr)} cannot be evaluated ({why})") from None


def _checked(x: Real) -> Real:
    """``x`` if it is a finite real number of drawable size; tiny is zero."""
    if isinstance(x, _CTX.mpc):
        if x.imag:
            raise NotDrawable("is complex")
        x = x.real
    if not _CTX.isfinite(x):
        raise NotDrawable("is infinite or undefined")
    if x:
        size = _CTX.mag(x)
        if size > MAX_MAGNITUDE:
            raise NotDrawable("is too large to draw")
        if size < -MAX_MAGNITUDE:
            return _CTX.zero
    return x


_LN2 = math.log(2)
_PLAIN = {  # sympy function -> mpmath function of the same real arguments
    sympy.sin: _CTX.sin,
    sympy.cos: _CTX.cos,
    sympy.tan: _CTX.tan,
    sympy.cot: _CTX.cot,
    sympy.sec: _CTX.sec,
    sympy.csc: _CTX.csc,
    sympy.asin: _CTX.asin,
    sympy.acos: _CTX.acos,
    sympy.atan: _CTX.atan,
    sympy.atan2: _CTX.atan2,
    sympy.exp: _CTX.exp,
    sympy.sinh: _CTX.sinh,
    sympy.cosh: _CTX.cosh,
    sympy.tanh: _CTX.tanh,
    sympy.asinh: _CTX.asinh,
    sympy.acosh: _CTX.acosh,
    sympy.atanh: _CTX.atanh,
    sympy.Abs: abs,
    sympy.sign: _CTX.sign,
    sympy.floor: _CTX.floor,
    sympy.ceiling: _CTX.ceil,
    sympy.Max: max,
    sympy.Min: min,
    sympy.re: lambda x: x,
    sympy.im: lambda x: _CTX.zero,
}


def _value(e: sympy.Basic, values: dict, memo: dict) -> Real:
    """One node's value (memoised: shared sub-expressions are evaluated once)."""
    if e in memo:
        return memo[e]
    if len(memo) >= MAX_NODES:
        raise NotDrawable("is too large an expression to draw")
    if len(memo) % 256 == 255:
        checkpoint()
    memo[e] = result = _checked(_node(e, values, memo))
    return result


def _node(e: sympy.Basic, values: dict, memo: dict) -> Real:
    if e.is_Symbol:
        if e not in values:
            raise NotDrawable(f"has no value for {e}")
        return values[e]
    if e.is_Integer:
        if int(e).bit_length() > MAX_MAGNITUDE + 1:
            raise NotDrawable("is too large to draw")
        return _CTX.mpf(int(e))
    if e.is_Rational:
        p, q = int(e.p), int(e.q)
        if p.bit_length() - q.bit_length() > MAX_MAGNITUDE + 1:
            raise NotDrawable("is too large to draw")
        if q.bit_length() - p.bit_length() > MAX_MAGNITUDE + 1:
            return _CTX.zero
        return _CTX.mpf(p) / q
    if e.is_Float:
        return +_CTX.make_mpf(e._mpf_)
    if isinstance(e, sympy.NumberSymbol):
        return _CTX.make_mpf(e._as_mpf_val(_CTX.prec))
    if e.is_Number or e is sympy.zoo or e is sympy.I:  # oo, -oo, nan, zoo, I
        raise NotDrawable("is infinite, undefined or complex")
    args = [_value(a, values, memo) for a in e.args]
    if e.is_Add:
        return _CTX.fsum(args)
    if e.is_Mul:
        return _CTX.fprod(args)
    if e.is_Pow:
        return _power(*args)
    if e.func in (sympy.exp, sympy.sinh, sympy.cosh, sympy.tanh):  # they grow like exp
        (x,) = args
        if e.func is sympy.tanh and abs(x) > 100:
            return _CTX.sign(x)
        if abs(x) > MAX_MAGNITUDE * _LN2:
            if e.func is sympy.exp and x < 0:
                return _CTX.zero
            raise NotDrawable("is too large to draw")
        return _PLAIN[e.func](x)
    if e.func is sympy.log:
        if args[0] <= 0:
            raise NotDrawable("takes the log of a number that is not positive")
        return _CTX.log(args[0])
    if e.func in _PLAIN:
        return _PLAIN[e.func](*args)
    raise NotDrawable(f"uses {type(e).__name__}, which the picture cannot evaluate")


def _power(base: Real, exponent: Real) -> Real:
    """``base**exponent`` for reals, with its size estimated before it is computed."""
    if not base:
        if exponent > 0:
            return _CTX.zero
        if exponent == 0:
            return _CTX.one
        raise NotDrawable("divides by zero")
    if base < 0 and not _CTX.isint(exponent):
        raise NotDrawable("is complex (a root of a negative number)")
    size = exponent * _CTX.log(abs(base), 2)  # log2 of the result's size
    if size > MAX_MAGNITUDE:
        raise NotDrawable("is too large to draw")
    if size < -MAX_MAGNITUDE:
        return _CTX.zero
    return _CTX.power(base, exponent)
