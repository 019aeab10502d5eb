"""Exact evaluation of sympy expressions in the prime field F_p, p ≈ 2⁶³.

Trigonometric and exponential functions are evaluated through z = e^{iq}:
for an argument ``a = Σ r_k·b_k`` (rational r_k, monomials b_k) each monomial
gets its own random field element u_b standing for e^{i·b/L}, so
e^{ia} = Π u_b^{r_k·L}; cos a = (e + 1/e)/2, sin a = (e − 1/e)/(2i). Since a
variable and e^{i·variable} are algebraically independent functions, giving
them independent random values is exactly the Schwartz–Zippel setting: a
non-zero expression vanishes at a random point with probability ≤ degree/p.
Multiples of π in an argument become roots of unity, which exist because
p − 1 is divisible by 2·lcm(1..32) (so sin(θ + π/2) = cos θ holds exactly).

Anything the field cannot represent faithfully (abs, inverse trig, logs,
fractional powers of composite bases) gets a consistent random value and marks
the point ``approximate``: a *wrong* verdict that rests on it is not trusted.

>>> import sympy
>>> x = sympy.Symbol("x")
>>> point = FieldPoint(seed=1)
>>> point.value(sympy.sin(x)**2 + sympy.cos(x)**2)
1
"""

from __future__ import annotations

import math
import random
from functools import reduce

import sympy

from .expressions import as_expr

L = reduce(lambda a, b: a * b // math.gcd(a, b), range(1, 33))  # lcm(1..32)
LAMBDA = L * 10**60  # denominators allowed in non-π arguments: decimals to 60 places
PRIME = 9220455659362147201
"""A prime below 2⁶³; see :func:`_find_prime` for how it was chosen."""


class Resample(Exception):
    """The expression is undefined at this point (a division by zero, a non-residue root)."""


def _find_prime() -> int:  # pragma: no cover - documents how PRIME was found
    k = (1 << 63) // (2 * L)
    while not sympy.isprime(k * 2 * L + 1):
        k -= 1
    return k * 2 * L + 1


def _root_of_unity(order: int) -> int:
    """A primitive ``order``-th root of unity in F_p."""
    factors = sympy.factorint(PRIME - 1)
    for g in range(2, 1000):
        if all(pow(g, (PRIME - 1) // f, PRIME) != 1 for f in factors):
            return pow(g, (PRIME - 1) // order, PRIME)
    raise AssertionError("no generator found")  # pragma: no cover


assert (PRIME - 1) % (2 * L) == 0
ZETA = _root_of_unity(2 * L)  # e^{iπ/L}
I_UNIT = pow(ZETA, L // 2, PRIME)  # e^{iπ/2} = i
INV2 = pow(2, -1, PRIME)

_OPAQUE = (
    sympy.Abs,
    sympy.sign,
    sympy.asin,
    sympy.acos,
    sympy.atan,
    sympy.atan2,
    sympy.log,
    sympy.Piecewise,
    sympy.floor,
    sympy.ceiling,
)


def inverse(a: int) -> int:
    if a % PRIME == 0:
        raise Resample("division by zero")
    return pow(a, -1, PRIME)


def field_square_root(value: int) -> int:
    """Some square root of ``value`` in F_p (the smaller representative)."""
    from flint import nmod
    from flint.utils.flint_exceptions import DomainError  # this path in flint 0.6 to 0.9

    if value % PRIME == 0:
        return 0
    try:
        r = int(nmod(value, PRIME).sqrt())
    except DomainError:  # a non-residue (nothing else: an old flint must fail loudly)
        raise Resample("no square root at this point") from None
    return min(r, PRIME - r)


def _prime_square_root(q: int) -> int:
    """√q consistent with the roots of unity used for trig (Gauss sums for odd q ≤ 31)."""
    if q == 2:  # e^{iπ/4} = (1 + i)/√2
        return (1 + I_UNIT) * inverse(pow(ZETA, L // 4, PRIME)) % PRIME
    if q > 32:
        return field_square_root(q)  # Resample if q is a non-residue (the caller goes opaque)
    omega = pow(ZETA, 2 * L // q, PRIME)  # e^{2πi/q}
    gauss = sum(sympy.legendre_symbol(a, q) * pow(omega, a, PRIME) for a in range(1, q))
    # Gauss: the sum is √q when q ≡ 1 (mod 4) and i·√q when q ≡ 3 (mod 4)
    return gauss % PRIME if q % 4 == 1 else gauss * inverse(I_UNIT) % PRIME


def integer_square_root(n: int) -> int:
    """√n for an integer, so that √3 agrees with sin(π/3) and √2 with cos(π/4)."""
    if n < 0:
        return I_UNIT * integer_square_root(-n) % PRIME
    if n.bit_length() > 64:
        return field_square_root(n % PRIME)
    out = 1
    for q, e in sympy.factorint(n).items():
        out = out * pow(q, e // 2, PRIME) % PRIME
        if e % 2:
            out = out * _prime_square_root(q) % PRIME
    return out


class FieldPoint:
    """A random point: every symbol and every exponential base gets a seeded random value.

    The same seed always gives the same values, so grading is reproducible. ``assigned``
    fixes the values of some symbols (a rate on a level set, :mod:`.trajectory`); every other
    symbol keeps the value the seed gives it.
    """

    def __init__(self, seed: int | str, assigned: dict[sympy.Symbol, int] | None = None):
        self.seed = str(seed)
        self.assigned = {k: v % PRIME for k, v in (assigned or {}).items()}
        self.values: dict[object, int] = {}
        self.cache: dict[sympy.Expr, tuple[int, bool]] = {}
        self.jets: dict[sympy.Expr, Jet] | None = {}  # see shared_jets
        self.jets_unknowns: dict[sympy.Symbol, int] | None = None
        self.approximate = False

    def random(self, key: object) -> int:
        if key not in self.values:  # seeding by a string is deterministic (sha512 of it)
            self.values[key] = random.Random(f"{self.seed}|{key!r}").randrange(2, PRIME - 1)
        return self.values[key]

    def value(self, expr: sympy.Expr) -> int:
        """The value of ``expr`` at this point; raises :class:`Resample` where undefined."""
        expr = as_expr(expr)
        hit = self.cache.get(expr)
        if hit is not None:
            self.approximate = self.approximate or hit[1]
            return hit[0]
        outer, self.approximate = self.approximate, False
        try:  # int(): sympy's numbers (from factorint, legendre_symbol) are not flint's
            value = int(self._value(expr)) % PRIME
        finally:
            inner = self.approximate
            self.approximate = outer or inner
        self.cache[expr] = (value, inner)
        return value

    def _value(self, e: sympy.Expr) -> int:
        if e.is_Integer:
            return int(e)
        if e.is_Rational:
            return int(e.p) * inverse(int(e.q))
        if e.is_Symbol:
            if e in self.assigned:
                return self.assigned[e]
            root = self.random(("symbol", e.name))
            return root * root  # a square, so that √symbol is exact (see square_root)
        if e is sympy.pi:
            return self.random("pi")
        if e is sympy.E:
            return self.exponential(sympy.Integer(1), imaginary=False)
        if e.is_Add:
            return sum(self.value(a) for a in e.args)
        if e.is_Mul:
            out = 1
            for a in e.args:
                out = out * self.value(a) % PRIME
            return out
        if e.is_Pow:
            return self.power(e)
        if isinstance(e, sympy.exp):
            return self.exponential(e.args[0], imaginary=False)
        if isinstance(e, (sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc)):
            z = self.exponential(e.args[0], imaginary=True)
            zi = inverse(z)
            cos = (z + zi) * INV2 % PRIME
            sin = (z - zi) * inverse(2 * I_UNIT) % PRIME
            if isinstance(e, sympy.sin):
                return sin
            if isinstance(e, sympy.cos):
                return cos
            if isinstance(e, sympy.tan):
                return sin * inverse(cos)
            if isinstance(e, sympy.cot):
                return cos * inverse(sin)
            return inverse(cos) if isinstance(e, sympy.sec) else inverse(sin)
        return self.opaque(e)

    def opaque(self, e: sympy.Expr) -> int:
        """A consistent random value for a construct the field cannot represent."""
        self.approximate = True
        return self.random(("opaque", sympy.srepr(e)))

    def power(self, e: sympy.Expr) -> int:
        base, exponent = e.args
        if exponent.is_Integer:
            n = int(exponent)
            b = self.value(base)
            return pow(b, n, PRIME) if n >= 0 else pow(inverse(b), -n, PRIME)
        if exponent.is_Rational and exponent.q == 2:
            root = self.square_root(base)
            n = int(exponent.p)
            return pow(root, n, PRIME) if n >= 0 else pow(inverse(root), -n, PRIME)
        if base is sympy.E:
            return self.exponential(exponent, imaginary=False)
        return self.opaque(e)

    def square_root(self, base: sympy.Expr) -> int:
        """√base with a consistent branch: √(a·b) = √a·√b, and √(s²) = s for symbols s."""
        if base.is_Symbol and base in self.assigned:  # its square root has no known branch
            self.approximate = True
            return field_square_root(self.assigned[base])
        if base.is_Symbol:
            return self.random(("symbol", base.name))
        if base.is_Mul:
            out = 1
            for factor in base.args:
                out = out * self.square_root(factor) % PRIME
            return out
        if base.is_Pow and base.args[1].is_Integer and int(base.args[1]) % 2 == 0:
            return self.value(sympy.Pow(base.args[0], base.args[1] / 2))
        if base.is_Rational:
            try:
                return integer_square_root(int(base.p)) * inverse(integer_square_root(int(base.q)))
            except Resample:  # √37 has no value in F_p: treat it as an independent constant
                return self.opaque(sympy.sqrt(base))
        content, primitive = base.as_content_primitive()
        if content != 1:  # √(2x² + 2y²) = √2·√(x² + y²): one branch, however sympy wrote it
            return self.square_root(content) * self.square_root(primitive) % PRIME
        self.approximate = True
        return field_square_root(self.value(base))

    def exponential(self, argument: sympy.Expr, imaginary: bool) -> int:
        """e^{i·argument} (or e^{argument}), as a product over the monomials of the argument.

        A multiple c·π becomes the root of unity ζ^{c·L}; any other monomial b
        has its own random base u_b standing for e^{i·b/Λ} with Λ = L·10⁶⁰, so
        arguments like θ/3 or the instant 1e-20 stay exact.
        """
        out = 1
        for term in sympy.Add.make_args(sympy.expand(argument)):
            coefficient, monomial = term.as_coeff_Mul()
            if imaginary and monomial is sympy.pi:
                scale, base = L, ZETA  # e^{iπ/L}
            else:
                scale, base = LAMBDA, self.random(("exp", imaginary, sympy.srepr(monomial)))
            if not coefficient.is_Rational or (scale * coefficient).q != 1:
                return self.opaque(sympy.exp(sympy.I * argument if imaginary else argument))
            power = int(scale * coefficient) % (PRIME - 1)
            out = out * pow(base, power, PRIME) % PRIME
        return out


IDENTITY_POINTS = 2  # independent points an identity must hold at
IDENTITY_ATTEMPTS = 16  # points tried for each, where one is undefined (a division by zero)


def identically_zero(expr: sympy.Expr) -> bool | None:
    """Whether ``expr`` is zero for every value of its symbols, by its value at random points
    of F_p (a non-zero expression vanishes at one with probability ≤ degree/p); None where
    the field cannot represent it faithfully (abs, inverse trig, the root of a sum), or it
    is undefined at every point tried.

    >>> x, a = sympy.symbols("x a")
    >>> identically_zero(sympy.sin(x + a) - sympy.sin(x)*sympy.cos(a) - sympy.cos(x)*sympy.sin(a))
    True
    >>> identically_zero(sympy.sin(x)**2 - sympy.sin(x))
    False
    >>> identically_zero(sympy.Abs(x) - x) is None
    True
    """
    for k in range(IDENTITY_POINTS):
        for attempt in range(IDENTITY_ATTEMPTS):
            point = FieldPoint(f"identity/{k}/{attempt}")
            try:
                value = point.value(expr)
            except Resample:
                continue
            if point.approximate:
                return None
            if value:
                return False
            break
        else:
            return None
    return True


class NotAffine(Exception):
    """An unknown sits in a denominator, a root or a function: the fast row evaluation of
    :func:`affine_values` does not apply, and the row is found by substitution instead."""


Jet = tuple[int, dict[int, int], int]  # the value at U = 0, at U = e_j for the j it holds,
# and a bound on its degree in the unknowns (from its structure: x*y is 2, (x + 1) - x is 1)


def affine_values(point: FieldPoint, expr: sympy.Expr, unknowns: dict[sympy.Symbol, int]):
    """The coefficient row of ``expr`` in the unknowns at ``point``, in one traversal.

    The values are those of ``e|U=e_j − e|U=0`` (one per unknown, by index) and ``e|U=0``
    — the row by substitution, evaluated — but each subexpression is evaluated once at
    U = 0 and again only at the unit points of the unknowns it contains. Raises
    :class:`NotAffine` where an unknown is not in a polynomial part of ``expr``.

    >>> x, y, a = sympy.symbols("x y a")
    >>> point = FieldPoint(seed=1)
    >>> affine_values(point, 3*x - a*y + 5, {x: 0, y: 1}) == [3, (-point.value(a)) % PRIME, 5]
    True
    """
    return affine_row(point, expr, unknowns)[0]


def affine_row(
    point: FieldPoint,
    expr: sympy.Expr,
    unknowns: dict[sympy.Symbol, int],
    memo: dict[sympy.Expr, Jet] | None = None,
) -> tuple[list[int], int]:
    """:func:`affine_values`, and a bound on the degree of ``expr`` in the unknowns: where it
    is at most 1 (no two unknowns multiplied, no power of one), the row *is* the
    expression, and no further evaluation need show that it is linear. ``memo`` holds the
    jets of subexpressions already evaluated at this point in these unknowns
    (:func:`shared_jets`); by default, this expression's own."""
    memo = {} if memo is None else memo
    base, at, degree = _jet(point, as_expr(expr), unknowns, memo)
    row = [0] * (len(unknowns) + 1)
    for j, v in at.items():
        row[j] = (v - base) % PRIME
    row[-1] = base
    return row, degree


def shared_jets(point: FieldPoint, unknowns: dict[sympy.Symbol, int]) -> dict[sympy.Expr, Jet]:
    """The jets of the subexpressions evaluated at ``point`` so far, for the rows of many
    equations in the same unknowns: a subexpression they share (a chain's joint, in the
    equations of every link below it) is evaluated once per point. A fresh memo where
    the point has been used with other unknowns, or where a value rested on an
    approximation (:func:`stop_sharing`): a shared jet would hide it from the next row.
    """
    other = point.jets_unknowns is not None and point.jets_unknowns is not unknowns
    if point.jets is None or other:
        return {}
    point.jets_unknowns = unknowns
    return point.jets


def stop_sharing(point: FieldPoint) -> None:
    """No more jets shared at ``point`` (a value there rests on an approximation)."""
    point.jets = None


_CONSTANT: dict[int, int] = {}
UNDEFINED = (sympy.nan, sympy.zoo, sympy.oo, -sympy.oo)


def _jet(point: FieldPoint, e: sympy.Expr, unknowns: dict, memo: dict) -> Jet:
    hit = memo.get(e)
    if hit is not None:
        return hit
    out: Jet
    if e.is_Add or e.is_Mul:
        parts = [_jet(point, a, unknowns, memo) for a in e.args]
        out = _combine(parts, e.is_Add)
    elif e.is_Symbol and e in unknowns:
        out = (0, {unknowns[e]: 1}, 1)
    elif e.is_Pow and e.args[1].is_Integer and int(e.args[1]) >= 0:
        base, at, degree = _jet(point, e.args[0], unknowns, memo)
        n = int(e.args[1])
        if at:
            out = (pow(base, n, PRIME), {j: pow(v, n, PRIME) for j, v in at.items()}, n * degree)
        else:
            out = (point.value(e), _CONSTANT, 0)
    elif any(e is u for u in UNDEFINED):  # nan, ∞: substitution will say it is undefined
        raise NotAffine(f"{e} in the expression")
    elif not any(s in unknowns for s in e.free_symbols):
        out = (point.value(e), _CONSTANT, 0)
    else:
        raise NotAffine(f"an unknown in {type(e).__name__}")
    memo[e] = out
    return out


def _combine(parts: list[Jet], add: bool) -> Jet:
    """The jet of a sum (``add``) or product of jets, in time linear in their entries (a
    link's row sums i terms of one unknown each: i entries, not i² by unknown and term)."""
    if add:
        base = sum(b for b, _, _ in parts) % PRIME
        if not any(at for _, at, _ in parts):  # free of the unknowns: one value
            return base, _CONSTANT, 0
        shift: dict[int, int] = {}  # e|U=e_j − e|U=0, summed over the terms holding j
        for b, at, _ in parts:
            for j, v in at.items():
                shift[j] = shift.get(j, 0) + v - b
        return base, {j: (base + d) % PRIME for j, d in shift.items()}, max(d for *_, d in parts)
    base = 1
    for b, _, _ in parts:
        base = base * b % PRIME
    if not any(at for _, at, _ in parts):
        return base, _CONSTANT, 0
    out = {}  # a product's few factors: each unknown's value through all of them
    for j in set().union(*(at for _, at, _ in parts)):
        v = 1
        for b, values, _ in parts:
            v = v * values.get(j, b) % PRIME
        out[j] = v
    return base, out, sum(d for *_, d in parts)
