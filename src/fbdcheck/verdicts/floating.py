"""The ``fast`` mode: float64 evaluation at random points, as WeBWorK and edX do it.

Given constants take the problem's values where it states them (else a random
value in [0.5, 2]); coordinates and rates are random in [−1.5, 1.5]. A
coefficient counts as zero when it is below 1e-10 of the size of its terms
(WeBWorK's "zero level", made relative), and ranks use a relative pivot
tolerance. This is quick and usually right; the benchmark shows where it is
not (values far from 1, cancellation, tiny wrong terms).
"""

from __future__ import annotations

import cmath
import math
import random
from collections.abc import Callable

import sympy

from ..expressions import as_expr
from ..field import Resample

ZERO_LEVEL = 1e-10
PIVOT_TOLERANCE = 1e-8

_FUNCTIONS: dict[type[sympy.Function], Callable[[complex], complex]] = {
    sympy.sin: cmath.sin,
    sympy.cos: cmath.cos,
    sympy.tan: cmath.tan,
    sympy.exp: cmath.exp,
    sympy.log: cmath.log,
    sympy.asin: cmath.asin,
    sympy.acos: cmath.acos,
    sympy.atan: cmath.atan,
    sympy.Abs: abs,
    sympy.sign: lambda z: (z.real > 0) - (z.real < 0),
    sympy.cot: lambda z: 1 / cmath.tan(z),
    sympy.sec: lambda z: 1 / cmath.cos(z),
    sympy.csc: lambda z: 1 / cmath.sin(z),
}


class FloatPoint:
    """A random real point; values are Python complex numbers (real in practice)."""

    def __init__(self, seed: int | str, fixed: dict[sympy.Symbol, float] | None = None):
        self.rng_seed = str(seed)
        self.fixed = fixed or {}
        self.values: dict[sympy.Symbol, float] = {}
        self.cache: dict[sympy.Expr, complex] = {}
        self.approximate = False

    def symbol(self, s: sympy.Symbol) -> float:
        if s not in self.values:
            if s in self.fixed:
                self.values[s] = self.fixed[s]
            else:
                rng = random.Random(f"{self.rng_seed}|{s.name}")
                low, high = (0.5, 2.0) if s.is_positive else (-1.5, 1.5)
                self.values[s] = rng.uniform(low, high)
        return self.values[s]

    def value(self, expr: sympy.Expr) -> complex:
        expr = as_expr(expr)
        hit = self.cache.get(expr)
        if hit is None:
            try:
                hit = self._value(expr)
            except (ZeroDivisionError, OverflowError, ValueError):
                raise Resample("undefined in floating point at this point") from None
            if not cmath.isfinite(hit):
                raise Resample("not finite at this point")
            self.cache[expr] = hit
        return hit

    def _value(self, e: sympy.Expr) -> complex:
        if e.is_Symbol:
            return complex(self.symbol(e))
        if e.is_Number or e is sympy.pi or e is sympy.E:
            return complex(float(e))
        if e.is_Add:
            return sum((self.value(a) for a in e.args), 0j)
        if e.is_Mul:
            out = 1 + 0j
            for a in e.args:
                out *= self.value(a)
            return out
        if e.is_Pow:
            base, exponent = (self.value(a) for a in e.args)
            if exponent.imag == 0 and float(exponent.real).is_integer():
                return base ** int(exponent.real)
            return base**exponent
        if isinstance(e, sympy.atan2):
            y, x = (self.value(a).real for a in e.args)
            return complex(math.atan2(y, x))
        for cls, fn in _FUNCTIONS.items():
            if isinstance(e, cls):
                return complex(fn(self.value(e.args[0])))
        raise Resample(f"no floating-point rule for {type(e).__name__}")

    def coefficient(self, expr: sympy.Expr) -> complex:
        """The value, or 0 when it is below the zero level relative to its terms."""
        v = self.value(expr)
        terms = sympy.Add.make_args(expr)
        scale = max(abs(self.value(t)) for t in terms) if len(terms) > 1 else abs(v)
        return 0j if abs(v) <= ZERO_LEVEL * scale else v


def off_the_solution(v: list[complex], rows: list[list[complex]]) -> float | None:
    """How far the equation ``v`` (coefficients, then the constant: Σ vⱼ·uⱼ + c = 0) is from
    holding at the solution of ``rows``, relative to its largest term; None where the rows
    do not determine every unknown.

    >>> round(off_the_solution([1, 0, -16.87], [[1, 0, -16.99], [0, 2, 9.81]]), 4)
    0.0071
    """
    n = len(v) - 1
    m = [list(r) for r in rows]
    pivots: list[int] = []
    for col in range(n):  # Gauss–Jordan with partial pivoting
        free = [i for i in range(len(m)) if i not in pivots]
        if not free:
            return None
        best = max(free, key=lambda i: abs(m[i][col]))
        if abs(m[best][col]) <= PIVOT_TOLERANCE * max(1.0, max(abs(x) for x in m[best])):
            return None
        for i in range(len(m)):
            if i != best and m[i][col]:
                k = m[i][col] / m[best][col]
                m[i] = [a - k * b for a, b in zip(m[i], m[best], strict=True)]
        pivots.append(best)
    u = [-m[i][n] / m[i][col] for col, i in enumerate(pivots)]
    terms = [a * x for a, x in zip(v, u, strict=False)] + [v[n]]
    size = max(abs(t) for t in terms)
    return abs(sum(terms)) / size if size else None


def float_rank(rows: list[list[complex]], width: int) -> int:
    """Rank by Gaussian elimination on rows scaled to unit size, with a relative tolerance."""
    m = []
    for row in rows:
        size = max((abs(v) for v in row), default=0.0)
        if size > 0:
            m.append([v / size for v in row])
    rank = 0
    for col in range(width):
        if rank == len(m):
            break
        pivot = max(range(rank, len(m)), key=lambda i: abs(m[i][col]))
        if abs(m[pivot][col]) <= PIVOT_TOLERANCE:
            continue
        m[rank], m[pivot] = m[pivot], m[rank]
        for i in range(rank + 1, len(m)):
            factor = m[i][col] / m[rank][col]
            if factor:
                m[i] = [a - factor * b for a, b in zip(m[i], m[rank], strict=True)]
        rank += 1
    return rank


def close(a: complex, b: complex, scale: float = 0.0) -> bool:
    """Equal to within the zero level, relative to the numbers themselves."""
    return abs(a - b) <= ZERO_LEVEL * max(abs(a), abs(b), scale)
