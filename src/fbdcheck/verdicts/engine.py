"""Row-space membership by exact rank tests at random points (docs/design.md §4).

Every reference equation is linear in the unknowns U (free accelerations and
unknown forces) with coefficients that are functions of the state. A student
equation is correct exactly when its coefficient row [∂e/∂U..., e|U=0] lies
in the row space of the reference rows. Membership is tested by comparing
ranks of the rows evaluated in F_p at two independent seeded random points on
the constraint manifold; a false accept has probability ≤ degree/p per point.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import sympy
from flint import nmod_mat

from ..expressions import as_expr
from .field import PRIME, FieldPoint, Resample
from .floating import FloatPoint, close, float_rank

SLOTS = ("first", "second")
ATTEMPTS = 64  # sample points tried per slot: each square root of a sum is undefined (a
# non-residue) at half of them, so a scene with three springs needs this many


def rank(rows: list[list[int]], width: int) -> int:
    """The rank of a matrix over F_p (python-flint's nmod_mat)."""
    if not rows:
        return 0
    return nmod_mat(len(rows), width, [int(v) for row in rows for v in row], PRIME).rank()


class ModularBackend:
    """``exact``: values in F_p, ranks by nmod_mat; equal means equal."""

    name = "exact"

    def point(self, seed: str) -> FieldPoint:
        return FieldPoint(seed)

    def coefficient(self, point: FieldPoint, expr: sympy.Expr) -> int:
        return point.value(expr)

    def rank(self, rows: list[list[int]], width: int) -> int:
        return rank(rows, width)

    def equal(self, a: int, b: int, scale: float = 0.0) -> bool:
        return (a - b) % PRIME == 0

    def ratio(self, a: int, b: int) -> int:
        return a * pow(b, -1, PRIME) % PRIME


class FloatBackend:
    """``fast``: float64 values, a relative zero level and a relative pivot tolerance."""

    name = "fast"

    def __init__(self, fixed: dict[sympy.Symbol, float] | None = None):
        self.fixed = fixed or {}

    def point(self, seed: str) -> FloatPoint:
        return FloatPoint(seed, self.fixed)

    def coefficient(self, point: FloatPoint, expr: sympy.Expr) -> complex:
        return point.coefficient(expr)

    def rank(self, rows: list[list[complex]], width: int) -> int:
        return float_rank(rows, width)

    def equal(self, a: complex, b: complex, scale: float = 0.0) -> bool:
        return close(a, b, scale)

    def ratio(self, a: complex, b: complex) -> complex:
        return a / b


class Backend(Protocol):
    """How a :class:`RankTester` evaluates: :class:`ModularBackend` or :class:`FloatBackend`.

    A backend's values (ints in F_p, or complex floats) and points go only back to the
    same backend, which the types here cannot pair: they are ``Any``.
    """

    name: str

    def point(self, seed: str) -> FieldPoint | FloatPoint: ...

    def coefficient(self, point: Any, expr: sympy.Expr) -> Any: ...

    def rank(self, rows: list[list[Any]], width: int) -> int: ...

    def equal(self, a: Any, b: Any, scale: float = 0.0) -> bool: ...

    def ratio(self, a: Any, b: Any) -> Any: ...


@dataclass
class Row:
    """An equation as coefficients: one expression per unknown, then the rest."""

    expr: sympy.Expr
    coefficients: list[sympy.Expr]
    defined: bool = True  # False: sympy could not evaluate it at U = 0 or 1 (atan2(F, F))


@dataclass
class Sample:
    point: FieldPoint | FloatPoint
    reference: list[list]
    approximate: bool


@dataclass
class Membership:
    """What the rank tests found for one equation."""

    status: str  # "in_span", "not_in_span", "zero", "nonlinear", "undefined", "disagree"
    proportional_to: int | None = None
    involved: list[int] = field(default_factory=list)
    approximate: bool = False


class RankTester:
    """Rank tests of equations against a fixed set of reference expressions."""

    def __init__(
        self,
        reference: list[sympy.Expr],
        unknowns: list[sympy.Symbol],
        seed: str = "0",
        backend: Backend | None = None,
    ):
        self.backend: Backend = backend or ModularBackend()
        self.unknowns = unknowns
        self.width = len(unknowns) + 1
        self.reference = [self.row(e) for e in reference]
        self.undefined = not all(r.defined for r in self.reference)
        self.seed = seed
        self._samples: dict[tuple[int, int], Sample] = {}

    def row(self, expr: sympy.Expr) -> Row:
        """Coefficients by substitution (e at U = unit vectors, minus e at U = 0).

        That is the coefficient exactly when ``expr`` is linear in U; whether it
        is, :meth:`evaluate` checks at every point.
        """
        zero = {u: 0 for u in self.unknowns}
        try:
            rest = expr.xreplace(zero)
            coefficients = [expr.xreplace({**zero, u: 1}) - rest for u in self.unknowns]
        except (TypeError, ValueError, ZeroDivisionError):  # sympy: atan2(0, 0) compared
            return Row(expr, [sympy.Integer(0)] * self.width, defined=False)
        if any(
            as_expr(c).has(sympy.nan, sympy.zoo, sympy.oo, -sympy.oo) for c in [*coefficients, rest]
        ):
            return Row(expr, [sympy.Integer(0)] * self.width, defined=False)
        return Row(expr, [*coefficients, rest])

    def sample(self, slot: int, attempt: int) -> Sample:
        key = (slot, attempt)
        if key not in self._samples:
            point = self.backend.point(f"{self.seed}/{SLOTS[slot]}/{attempt}")
            value = self.backend.coefficient
            rows = [[value(point, c) for c in r.coefficients] for r in self.reference]
            self._samples[key] = Sample(point, rows, point.approximate)
        return self._samples[key]

    def evaluate(self, row: Row, slot: int) -> tuple[Sample, list[Any], bool]:
        """The row at a point of this slot where everything is defined; and whether linear."""
        for attempt in range(ATTEMPTS):
            try:
                s = self.sample(slot, attempt)
                s.point.approximate = False
                values = [self.backend.coefficient(s.point, c) for c in row.coefficients]
                total = s.point.value(row.expr)
                terms = [v * s.point.value(u) for v, u in zip(values, self.unknowns, strict=False)]
                terms.append(values[-1])
                scale = max(abs(t) for t in terms) if isinstance(total, complex) else 0.0
                linear = self.backend.equal(total, sum(terms), scale)
                return s, values, linear
            except Resample:
                continue
        raise Resample("undefined at every sample point")

    def membership(self, row: Row) -> Membership:
        found = []
        approximate = False
        if self.undefined:  # a reference row the sample points cannot evaluate: no verdict
            return Membership("undefined")
        if not row.defined:  # a linear expression is defined everywhere
            return Membership("nonlinear")
        for slot in range(len(SLOTS)):
            try:
                s, values, linear = self.evaluate(row, slot)
            except Resample:
                return Membership("undefined")
            if not linear:
                return Membership("nonlinear")
            approximate = approximate or s.approximate or s.point.approximate
            found.append((s, values))
        if all(not any(v) for _, v in found):
            return Membership("zero", approximate=approximate)
        r = self.backend.rank
        spans = [r(s.reference + [v], self.width) == r(s.reference, self.width) for s, v in found]
        if spans[0] != spans[1]:
            return Membership("disagree", approximate=approximate)
        if not spans[0]:
            return Membership("not_in_span", approximate=approximate)
        for i in range(len(self.reference)):
            if all(
                any(s.reference[i]) and r([s.reference[i], v], self.width) == 1 for s, v in found
            ):
                return Membership("in_span", proportional_to=i, approximate=approximate)
        involved = [i for i in range(len(self.reference)) if self._needed(i, found[0])]
        return Membership("in_span", involved=involved, approximate=approximate)

    def explains(self, row: Row, index: int, replacement: Row, also: dict | None = None) -> int:
        """How well an edit of reference row ``index`` explains ``row``: 2 if ``row`` is the
        edited equation rescaled, 1 if it lies in the span of the reference so edited, else 0.
        ``also`` replaces further rows (index -> Row) in the same edit.

        A wrong equation that does is explained by the edit (a mistake of the
        reference equation it aimed at); tested at both points, like membership.
        """
        r = self.backend.rank
        n = self.width - 1
        strength = 2
        for slot in range(len(SLOTS)):
            try:
                s, values, linear = self.evaluate(row, slot)
                edited = [self.backend.coefficient(s.point, c) for c in replacement.coefficients]
            except Resample:
                return 0
            if not linear or not any(edited):
                return 0
            if r([edited, values], self.width) == 1:  # the edited equation itself, rescaled
                continue
            strength = 1
            rows = [*s.reference[:index], edited, *s.reference[index + 1 :]]
            for j, other in (also or {}).items():
                rows[j] = [self.backend.coefficient(s.point, c) for c in other.coefficients]
            if r([v[:n] for v in rows], n) != r([v[:n] for v in s.reference], n):
                # the edit leaves an unknown undetermined (a reaction dropped from the only
                # equation it is in): the span then holds every equation free of it
                return 0
            if not any(v[n] for v in rows):
                # the edited system is homogeneous: its solution is U = 0, which every
                # equation without a constant term satisfies
                return 0
            if r([*rows, values], self.width) != r(rows, self.width):
                return 0
        return strength

    def _needed(self, i: int, found: tuple[Sample, list[Any]]) -> bool:
        s, v = found
        rest = s.reference[:i] + s.reference[i + 1 :]
        r = self.backend.rank
        return r(rest + [v], self.width) != r(rest, self.width)

    def agreement(self, row: Row) -> list[int]:
        """Per reference row, how many non-zero coefficients of ``row`` equal it, best scaled.

        A sign error or a missing term changes one coefficient, so the reference
        equation a wrong equation was aimed at agrees with it in all the others.
        """
        try:
            s, values, _ = self.evaluate(row, 0)
        except Resample:
            return [0] * len(self.reference)
        b = self.backend
        counts = []
        for ref in s.reference:
            best = 0
            for r, v in zip(ref, values, strict=True):
                if r and v:
                    k = b.ratio(v, r)
                    pairs = zip(ref, values, strict=True)
                    best = max(best, sum(bool(x or y) and b.equal(k * x, y) for x, y in pairs))
            counts.append(best)
        return counts

    def is_zero(self, expr: sympy.Expr) -> bool:
        """Whether an expression vanishes identically (tested at both slots; an expression
        undefined at every point of a slot is not proven zero)."""
        for slot in range(len(SLOTS)):
            for attempt in range(ATTEMPTS):
                try:
                    point = self.sample(slot, attempt).point
                    if self.backend.coefficient(point, expr):
                        return False
                    break
                except Resample:
                    continue
            else:
                return False
        return True

    def covered(self, rows: list[Row]) -> list[bool]:
        """Per reference row, whether it lies in the span of ``rows`` (at both points): the
        reference equations a student's correct equations account for."""
        covered = [True] * len(self.reference)
        for slot in range(len(SLOTS)):
            for attempt in range(ATTEMPTS):
                try:
                    s = self.sample(slot, attempt)
                    value = self.backend.coefficient
                    a = [[value(s.point, c) for c in r.coefficients] for r in rows]
                    break
                except Resample:
                    continue
            else:
                return [False] * len(self.reference)
            r = self.backend.rank
            base = r(a, self.width)
            for i, ref in enumerate(s.reference):
                covered[i] = covered[i] and r([*a, ref], self.width) == base
        return covered

    def undetermined(self, rows: list[Row]) -> list[int]:
        """Indices of the unknowns that ``rows`` leave undetermined."""
        if self.undefined:
            raise Resample("a reference equation cannot be evaluated")
        n = len(self.unknowns)
        free: set[int] = set()
        for slot in range(len(SLOTS)):
            for attempt in range(ATTEMPTS):
                try:
                    point = self.sample(slot, attempt).point
                    value = self.backend.coefficient
                    a = [[value(point, c) for c in r.coefficients[:-1]] for r in rows]
                    break
                except Resample:
                    continue
            else:
                raise Resample(f"undefined at {ATTEMPTS} sample points")
            r = self.backend.rank
            base = r(a, n)
            free.update(j for j in range(n) if r(a + [[int(k == j) for k in range(n)]], n) != base)
        return sorted(free)
