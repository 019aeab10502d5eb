"""A symbolic proof that an expression is zero, by polynomial arithmetic.

Each sine and cosine is written through z = e^{i·b/L} for each monomial b of its
argument (L clears the denominators of b's rational coefficients), so sin(θ/2 + φ) is
(z_θ·z_φ² − 1/(z_θ·z_φ²))/(2i) with z_θ = e^{iθ/2}, z_φ = e^{iφ/2}; a real exponential
likewise. The expression is then a Laurent polynomial in the symbols, the z's and i,
with rational coefficients, computed in sympy's sparse polynomial ring: 1/s, 1/z and i
are generators of their own, and at the end each term's exponents of s and 1/s (z and
1/z) are netted and i² = −1 applied. What is left is the canonical form; it is zero
exactly when the expression is identically zero as a function of independent
symbols, so zero is a proof, and for the trigonometric polynomials of mechanics (sums
of products of sines and cosines of sums of angles) it decides. Anything else (a root,
the inverse of a sum, an inverse trigonometric function) is a generator of its own:
the proof then holds whatever its value, and a relation it would need is not seen.

>>> import sympy
>>> x, y = sympy.symbols("x y", real=True)
>>> is_zero(sympy.sin(x + y) - sympy.sin(x)*sympy.cos(y) - sympy.cos(x)*sympy.sin(y))
True
>>> is_zero(sympy.cos(x)**2 - 1)
False
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from itertools import combinations

import sympy
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, ring

from ..expressions import as_expr

Key = tuple  # a generator: ("s", symbol) or ("1/s", symbol), ("z", b) or ("1/z", b), ...
PAIRS = {"s": "1/s", "z": "1/z", "e": "1/e"}  # a generator and its inverse, netted at the end
MAX_LAPLACE = 5  # minors up to this size by cofactors; larger ones by sympy's det first


class Converter:
    """Expressions into one polynomial ring, its generators found as they are met."""

    def __init__(self, exprs: Sequence[sympy.Expr]):
        self.keys: dict[Key, int] = {}
        seen: set = set()
        for e in exprs:
            self._collect(e, seen)
        names = [f"g{i}" for i in range(len(self.keys))] or ["g0"]
        self.ring, *self.gens = ring(names, QQ)
        self.memo: dict[sympy.Expr, PolyElement] = {}
        self.scales = scales(exprs)

    # the generators ------------------------------------------------------------------

    def _key(self, key: Key) -> int:
        if key not in self.keys:
            self.keys[key] = len(self.keys)
        return self.keys[key]

    def _collect(self, e: sympy.Expr, seen: set) -> None:
        """Register every generator ``e`` needs (the same walk as :meth:`convert`)."""
        for kind, key, _ in self._leaves(e, seen):
            self._key((kind, key))
            if kind in PAIRS:
                self._key((PAIRS[kind], key))

    def _leaves(self, e: sympy.Expr, seen: set):
        if e.is_Rational or e in seen:  # a shared subexpression: its generators are known
            return
        seen.add(e)
        if e.is_Add or e.is_Mul:
            for a in e.args:
                yield from self._leaves(a, seen)
        elif e.is_Pow and e.exp.is_Integer:
            base = e.base
            if base.is_Symbol or base is sympy.pi:
                yield "s", base, None
            else:
                if e.exp < 0:
                    yield "opaque", base, None  # 1/(a + b): a generator of its own
                else:
                    yield from self._leaves(base, seen)
        elif e is sympy.I:
            yield "i", None, None
        elif e.is_Symbol or e is sympy.pi:
            yield "s", e, None
        elif isinstance(e, (sympy.sin, sympy.cos, sympy.exp)) and self._angle(e) is not None:
            kind = "e" if isinstance(e, sympy.exp) else "z"
            for _, b in self._angle(e) or []:
                if b is not sympy.pi:  # e^{iπc}, 2c an integer, is i^{2c}
                    yield kind, b, None
            if kind == "z":
                yield "i", None, None
        else:
            yield "opaque", e, None

    @staticmethod
    @functools.cache
    def _angle(f: sympy.Expr) -> list[tuple[sympy.Rational, sympy.Expr]] | None:
        """The argument as (rational coefficient, monomial) pairs; None if it is not a sum of
        those, holds a function of its own (a function of a function is opaque), or a
        multiple of π other than of π/2 (whose exponential is a power of i)."""
        argument = f.args[0]
        if argument.has(sympy.sin, sympy.cos, sympy.exp, sympy.tan):
            return None
        out = []
        for term in sympy.Add.make_args(sympy.expand(argument)):
            c, b = term.as_coeff_Mul()
            if not c.is_Rational or (b.has(sympy.pi) and b is not sympy.pi):
                return None
            if b is sympy.pi and (isinstance(f, sympy.exp) or (2 * c).q != 1):
                return None
            out.append((c, b))
        return out

    # the conversion ------------------------------------------------------------------

    def gen(self, kind: str, key: object) -> PolyElement:
        return self.gens[self.keys[(kind, key)]]

    def convert(self, e: sympy.Expr) -> PolyElement:
        hit = self.memo.get(e)
        if hit is None:
            hit = self.memo[e] = self._convert(e)
        return hit

    def _convert(self, e: sympy.Expr) -> PolyElement:
        r = self.ring
        if e.is_Rational:
            return r(QQ(int(e.p), int(e.q)))
        if e.is_Add:
            return r.add(*(self.convert(a) for a in e.args))
        if e.is_Mul:
            out = r.one
            for a in e.args:
                out *= self.convert(a)
            return out
        if e.is_Pow and e.exp.is_Integer:
            n, base = int(e.exp), e.base
            if base.is_Symbol or base is sympy.pi:
                return self.gen("s" if n > 0 else "1/s", base) ** abs(n)
            if n < 0:
                return self.gen("opaque", base) ** -n
            return self.convert(base) ** n
        if e is sympy.I:
            return self.gen("i", None)
        if e.is_Symbol or e is sympy.pi:
            return self.gen("s", e)
        if isinstance(e, (sympy.sin, sympy.cos, sympy.exp)) and self._angle(e) is not None:
            return self._function(e)
        return self.gen("opaque", e)

    def _power(self, kind: str, b: sympy.Expr, n: int) -> PolyElement:
        return self.gen(kind if n >= 0 else PAIRS[kind], b) ** abs(n)

    def _function(self, f: sympy.Expr) -> PolyElement:
        terms = self._angle(f) or []
        kind = "e" if isinstance(f, sympy.exp) else "z"
        up, down = self.ring.one, self.ring.one
        i = self.gens[self.keys["i", None]] if kind == "z" else None
        for c, b in terms:  # z_b stands for e^{i·b/L_b}, L_b the same in every argument
            if b is sympy.pi:  # e^{iπc} = i^{2c} (i^4 = 1: a non-negative power)
                assert i is not None
                up *= i ** int((2 * c) % 4)
                down *= i ** int((-2 * c) % 4)
                continue
            n = int(c * self.scales[kind, b])
            up *= self._power(kind, b, n)
            down *= self._power(kind, b, -n)
        if kind == "e":
            return up
        half = self.ring(QQ(1, 2))
        assert i is not None
        if isinstance(f, sympy.cos):
            return (up + down) * half
        return (up - down) * half * (-i)  # 1/(2i) = −i/2

    # the canonical form ----------------------------------------------------------------

    def net(self, p: PolyElement) -> dict[tuple[int, ...], object]:
        """``p`` as a Laurent polynomial: s·(1/s) = 1, z·(1/z) = 1 and i² = −1 applied, each
        monomial's exponents netted onto the generator (negative for an inverse)."""
        inverse = {
            self.keys[PAIRS[k], key]: self.keys[k, key] for k, key in self.keys if k in PAIRS
        }
        i = self.keys.get(("i", None))
        folded: dict[tuple[int, ...], object] = {}
        for monomial, coefficient in p.terms():
            net = list(monomial)
            for j, partner in inverse.items():
                net[partner] -= net[j]
                net[j] = 0
            if i is not None:
                power = net[i] % 4
                net[i] = power % 2
                if power >= 2:
                    coefficient = -coefficient
            key = tuple(net)
            folded[key] = folded.get(key, QQ(0)) + coefficient
        return {k: c for k, c in folded.items() if c}

    def vanishes(self, p: PolyElement) -> bool:
        """Whether ``p`` is zero once s·(1/s) = 1, z·(1/z) = 1 and i² = −1."""
        return not self.net(p)

    def polynomial_rows(self, rows: list[list[PolyElement]]) -> list[list[PolyElement]]:
        """The rows netted (:meth:`net`), each then multiplied by the monomial that clears
        its negative exponents: polynomials again, whose determinant is the original's
        times a monomial (a unit), so zero exactly when it is — and smaller, with nothing
        left for a product to carry that s·(1/s) = 1 would cancel."""
        out = []
        for row in rows:
            nets = [self.net(e) for e in row]
            low = [min((m[g] for d in nets for m in d), default=0) for g in range(len(self.gens))]
            shift = [max(-b, 0) for b in low]
            out.append([self.ring.from_dict(_shifted(d, shift)) for d in nets])
        return out


def _shifted(terms: dict[tuple[int, ...], object], shift: list[int]) -> dict:
    """The terms times the monomial with exponents ``shift``."""
    return {tuple(e + k for e, k in zip(m, shift, strict=True)): c for m, c in terms.items()}


def scales(exprs: Sequence[sympy.Expr]) -> dict[tuple[str, sympy.Expr], int]:
    """L for each monomial b of the arguments: the lcm of the denominators of its
    coefficients in all of them (``"z"``: of sines and cosines, ``"e"``: of exponentials)."""
    table: dict[tuple[str, sympy.Expr], int] = {}
    for e in exprs:
        for f in e.atoms(sympy.sin, sympy.cos, sympy.exp):
            kind = "e" if isinstance(f, sympy.exp) else "z"
            for c, b in Converter._angle(f) or []:
                if b is not sympy.pi:
                    table[kind, b] = int(sympy.ilcm(table.get((kind, b), 1), c.q))
    return table


def is_zero(expr: sympy.Expr) -> bool:
    """Whether ``expr`` is proved identically zero (see the module's docstring)."""
    return minors_vanish([[[expr]]])


def minors_vanish(matrices: Sequence[Sequence[Sequence[sympy.Expr]]]) -> bool:
    """Whether the determinant of every matrix is proved identically zero."""
    matrices = [[[as_expr(e) for e in row] for row in m] for m in matrices]  # ints too
    entries = [e for m in matrices for row in m for e in row]
    converter = Converter(entries)
    for m in matrices:
        if len(m) > MAX_LAPLACE:  # sympy's division-free determinant, then the ring
            value = converter.convert(sympy.Matrix(m).det(method="berkowitz"))
        else:
            rows = converter.polynomial_rows([[converter.convert(e) for e in row] for row in m])
            value = determinant(rows, converter.ring)
        if not converter.vanishes(value):
            return False
    return True


def determinant(rows: list[list[PolyElement]], r) -> PolyElement:
    """The determinant of a small square matrix of ring elements by cofactors (no division,
    so nothing but ring arithmetic), each time along the row or column with the most zero
    entries: a zero line ends it at once, and no product is formed of a term that a zero
    cancels.

    >>> R, x, y = ring("x y", QQ)
    >>> determinant([[x, y, 0], [y, x, 0], [x, 1, 0]], R)
    0
    >>> determinant([[x, y], [y, x]], R) == x**2 - y**2
    True
    """
    n = len(rows)
    if n == 1:
        return rows[0][0]
    columns = [list(c) for c in zip(*rows, strict=True)]
    if _proportional_pair(rows) or _proportional_pair(columns):  # a student's row, rescaled
        return r.zero
    lines = [(sum(not e for e in rows[i]), False, i) for i in range(n)]
    lines += [(sum(not rows[i][j] for i in range(n)), True, j) for j in range(n)]
    zeros, by_column, k = max(lines)
    if zeros == n:
        return r.zero
    total = r.zero
    for m in range(n):
        i, j = (m, k) if by_column else (k, m)
        if not rows[i][j]:
            continue
        minor = [[e for c, e in enumerate(row) if c != j] for a, row in enumerate(rows) if a != i]
        term = rows[i][j] * determinant(minor, r)
        total += term if (i + j) % 2 == 0 else -term
    return total


def _proportional_pair(lines: list[list[PolyElement]]) -> bool:
    """Whether two of the lines are multiples of each other by a rational number (which
    makes the determinant zero without a product: a student's equation that is a reference
    equation rescaled gives such a pair)."""
    for a, b in combinations(lines, 2):
        k = next((j for j, e in enumerate(a) if e), None)
        if k is None or not b[k]:
            continue
        factor = b[k].LC / a[k].LC
        if all(y == x * factor for x, y in zip(a, b, strict=True)):
            return True
    return False
