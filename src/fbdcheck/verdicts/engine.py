"""Row-space membership by exact rank tests at random points (docs/design.md §4).

Every reference equation is linear in the unknowns U (free accelerations and
unknown forces) with coefficients that are functions of the state. A student
equation is correct exactly when its coefficient row [∂e/∂U..., e|U=0] lies
in the row space of the reference rows. Membership is tested by comparing
ranks of the rows evaluated in F_p at two independent seeded random points on
the constraint manifold; a false accept has probability ≤ degree/p per point.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from operator import itemgetter, mul
from typing import Any, Protocol

import sympy
from flint import fmpz_mat, nmod_mat

from ..expressions import as_expr
from ..field import (
    PRIME,
    FieldPoint,
    NotAffine,
    Resample,
    affine_row,
    shared_jets,
    stop_sharing,
)
from .floating import FloatPoint, close, float_rank

SLOTS = ("first", "second")
ATTEMPTS = 64  # sample points tried per slot: each square root of a sum is undefined (a
# non-residue) at half of them, so a scene with three springs needs this many


def rank(rows: list[list[int]], width: int) -> int:
    """The rank of a matrix over F_p (python-flint's nmod_mat)."""
    if not rows:
        return 0
    return matrix(rows, width).rank()


def matrix(rows: list[list[int]], width: int) -> nmod_mat:
    """``rows`` as an nmod_mat, by way of an fmpz_mat: python-flint converts each entry
    to an nmod_mat's at about half a microsecond, to an fmpz_mat's in two thirds of that
    (a 48 × 49 matrix: 1.5 ms and 1.0 ms), and the reduction mod p is one call."""
    if not rows or not width:
        return nmod_mat(len(rows), width, [], PRIME)
    return nmod_mat(fmpz_mat(rows), PRIME)


class RankMembership:
    """Membership, multiples and the rows needed, by ranks (``rank`` is the backend's)."""

    def rank(self, rows: list[list[Any]], width: int) -> int:
        raise NotImplementedError

    def spans(self, sample: Sample, v: list[Any], width: int) -> bool:
        return self.rank([*sample.reference, v], width) == self.rank(sample.reference, width)

    def reference_rank(self, sample: Sample, width: int) -> int:
        """The rank of the reference rows at ``sample``."""
        return self.rank(sample.reference, width)

    def coefficient_rank(self, sample: Sample, width: int) -> int:
        """The rank of the reference rows' unknowns' columns at ``sample``."""
        return self.rank([r[: width - 1] for r in sample.reference], width - 1)

    def proportional(self, reference: list[Any], v: list[Any]) -> bool:
        """Whether ``v`` is a multiple of a non-zero ``reference``."""
        return any(reference) and self.rank([reference, v], len(v)) == 1

    def multiples(self, sample: Sample, v: list[Any]) -> list[int]:
        """The reference rows at ``sample`` of which ``v`` is a multiple, in order."""
        return [i for i, r in enumerate(sample.reference) if self.proportional(r, v)]

    def edited_spans(self, sample: Sample, rows: list[list[Any]], v: list[Any], width: int) -> bool:
        """Whether ``v`` is in the span of ``rows``, the reference at ``sample`` edited, where
        the edit keeps every unknown determined and the system not homogeneous.

        An edit that leaves an unknown undetermined (a reaction dropped from the only
        equation it is in) spans every equation free of it; a homogeneous system's
        solution is U = 0, which every equation without a constant term satisfies.
        """
        n = width - 1
        r = self.rank
        if r([x[:n] for x in rows], n) != r([x[:n] for x in sample.reference], n):
            return False
        if not any(x[n] for x in rows):
            return False
        return r([*rows, v], width) == r(rows, width)

    def replaced_spans(
        self, sample: Sample, index: int, edited: list[Any], v: list[Any], width: int
    ) -> bool:
        """:meth:`edited_spans` for the reference with row ``index`` replaced by ``edited``."""
        rows = [*sample.reference[:index], edited, *sample.reference[index + 1 :]]
        return self.edited_spans(sample, rows, v, width)

    def undetermined(self, rows: list[list[Any]], n: int) -> list[int]:
        """The columns j for which the unit row e_j is not a combination of ``rows``."""
        base = self.rank(rows, n)
        return [
            j for j in range(n) if self.rank([*rows, [int(k == j) for k in range(n)]], n) != base
        ]

    def needed(self, sample: Sample, v: list[Any], width: int) -> list[int]:
        """The reference rows without which ``v`` (in their span) is not in it."""
        out = []
        for i in range(len(sample.reference)):
            rest = sample.reference[:i] + sample.reference[i + 1 :]
            if self.rank([*rest, v], width) != self.rank(rest, width):
                out.append(i)
        return out


class ModularBackend(RankMembership):
    """``exact``: values in F_p, ranks by nmod_mat; equal means equal.

    A row is evaluated in one pass over its expression (:func:`.field.affine_values`),
    and each point's reference rows are row-reduced once (:class:`Echelon`).
    """

    name = "exact"

    def point(self, seed: str) -> FieldPoint:
        return FieldPoint(seed)

    def coefficient(self, point: FieldPoint, expr: sympy.Expr) -> int:
        return point.value(expr)

    def row(
        self, point: FieldPoint, row: Row, index: dict[sympy.Symbol, int]
    ) -> tuple[list[int], bool]:
        """The row's values, and whether it is linear by its structure (no product of
        unknowns: no need to test it at a point)."""
        if row.by_expression and not row.known_undefined:  # (undefined: zero coefficients)
            try:
                values, degree = affine_row(point, row.expr, index, shared_jets(point, index))
                row.evaluated()
                return values, degree <= 1
            except NotAffine:
                pass
            finally:
                if point.approximate:  # (the row's own: RankTester._row clears it before)
                    stop_sharing(point)
        return [point.value(c) for c in row.coefficients], False

    def rank(self, rows: list[list[int]], width: int) -> int:
        return rank(rows, width)

    def spans(self, sample: Sample, v: list[int], width: int) -> bool:
        return echelon(sample, width).spans(v)

    def reference_rank(self, sample: Sample, width: int) -> int:
        return echelon(sample, width).rank

    def coefficient_rank(self, sample: Sample, width: int) -> int:
        return left_rank(sample, width - 1)

    def proportional(self, reference: list[int], v: list[int]) -> bool:
        pivot = next((j for j, x in enumerate(reference) if x), None)
        if pivot is None:
            return False
        k = v[pivot] * pow(reference[pivot], -1, PRIME) % PRIME
        return all((k * x - y) % PRIME == 0 for x, y in zip(reference, v, strict=True))

    def multiples(self, sample: Sample, v: list[int]) -> list[int]:
        """By one look-up of ``v`` scaled to a leading 1 among the reference rows so scaled
        (made once per point), not a test per row."""
        if not any(v):  # zero is a multiple of every non-zero row
            return [i for i, r in enumerate(sample.reference) if any(r)]
        if sample.scaled is None:
            sample.scaled = {}
            for i, r in enumerate(sample.reference):
                if any(r):
                    sample.scaled.setdefault(_leading_one(r), []).append(i)
        return sample.scaled.get(_leading_one(v), [])

    def needed(self, sample: Sample, v: list[int], width: int) -> list[int]:
        return echelon(sample, width).needed(v)

    def replaced_spans(
        self, sample: Sample, index: int, edited: list[int], v: list[int], width: int
    ) -> bool:
        """By reductions against the other rows, each reduced once per point and row: the
        edit spans ``v`` when what is left of ``v`` is a multiple of what is left of it."""
        n = width - 1
        others, others_left, constant = without(sample, index, width)
        if others_left.rank + any(others_left.residual(edited[:n])) != left_rank(sample, n):
            return False
        if not constant and not edited[n]:
            return False
        rest = others.residual(v)
        if not any(rest):
            return True
        reach = others.residual(edited)
        return any(reach) and self.proportional(reach, rest)

    def undetermined(self, rows: list[list[int]], n: int) -> list[int]:
        """From the reduced rows: e_j is a combination exactly when a reduced row is e_j."""
        if not rows or not n:
            return list(range(n))
        reduced, r = matrix(rows, n).rref()
        if r == n:  # every unit row is a combination: no entry needs reading
            return []
        entries = reduced.entries()  # nmod values, tested without converting them
        unit = set()
        for k in range(r):
            nonzero = [j for j, x in enumerate(entries[k * n : (k + 1) * n]) if x]
            if len(nonzero) == 1:
                unit.add(nonzero[0])
        return [j for j in range(n) if j not in unit]

    def equal(self, a: int, b: int, scale: float = 0.0) -> bool:
        return (a - b) % PRIME == 0

    def ratio(self, a: int, b: int) -> int:
        return a * pow(b, -1, PRIME) % PRIME


def echelon(sample: Sample, width: int) -> Echelon:
    if sample.echelon is None:
        sample.echelon = Echelon(sample.reference, width)
    return sample.echelon


def without(sample: Sample, index: int, width: int) -> tuple[Echelon, Echelon, bool]:
    """The reference rows but ``index`` reduced, their unknowns' columns reduced, and whether
    any of them has a constant term."""
    if index not in sample.without:
        n = width - 1
        rows = sample.reference[:index] + sample.reference[index + 1 :]
        left = Echelon([r[:n] for r in rows], n)
        sample.without[index] = (Echelon(rows, width), left, any(r[n] for r in rows))
    return sample.without[index]


def left_rank(sample: Sample, n: int) -> int:
    """The rank of the reference rows' unknowns' columns."""
    if sample.left_rank is None:
        sample.left_rank = rank([r[:n] for r in sample.reference], n)
    return sample.left_rank


class FloatBackend(RankMembership):
    """``fast``: float64 values, a relative zero level and a relative pivot tolerance."""

    name = "fast"

    def __init__(self, fixed: dict[sympy.Symbol, float] | None = None):
        self.fixed = fixed or {}

    def point(self, seed: str) -> FloatPoint:
        return FloatPoint(seed, self.fixed)

    def coefficient(self, point: FloatPoint, expr: sympy.Expr) -> complex:
        return point.coefficient(expr)

    def row(
        self, point: FloatPoint, row: Row, index: dict[sympy.Symbol, int]
    ) -> tuple[list[complex], bool]:
        return [point.coefficient(c) for c in row.coefficients], False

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

    def row(
        self, point: Any, row: Row, index: dict[sympy.Symbol, int]
    ) -> tuple[list[Any], bool]: ...

    def spans(self, sample: Sample, v: list[Any], width: int) -> bool: ...

    def proportional(self, reference: list[Any], v: list[Any]) -> bool: ...

    def multiples(self, sample: Sample, v: list[Any]) -> list[int]: ...

    def needed(self, sample: Sample, v: list[Any], width: int) -> list[int]: ...

    def edited_spans(
        self, sample: Sample, rows: list[list[Any]], v: list[Any], width: int
    ) -> bool: ...

    def replaced_spans(
        self, sample: Sample, index: int, edited: list[Any], v: list[Any], width: int
    ) -> bool: ...

    def undetermined(self, rows: list[list[Any]], n: int) -> list[int]: ...

    def rank(self, rows: list[list[Any]], width: int) -> int: ...

    def reference_rank(self, sample: Sample, width: int) -> int: ...

    def coefficient_rank(self, sample: Sample, width: int) -> int: ...

    def equal(self, a: Any, b: Any, scale: float = 0.0) -> bool: ...

    def ratio(self, a: Any, b: Any) -> Any: ...


class Row:
    """An equation as coefficients: one per unknown, then the rest (the value at U = 0).

    The coefficients as expressions (by substitution: e at U = unit vectors, minus e
    at U = 0) are made only when asked for; the rank tests evaluate the row at their
    points directly (:meth:`RankTester.values`). That is the coefficient exactly when
    ``expr`` is linear in U; whether it is, :meth:`RankTester.evaluate` checks at every
    point.
    """

    def __init__(
        self,
        expr: sympy.Expr,
        unknowns: list[sympy.Symbol],
        coefficients: list[sympy.Expr] | None = None,
        defined: bool | None = None,
    ):
        self.expr = expr
        self.unknowns = unknowns
        self._given = self._coefficients = coefficients
        # False: sympy cannot evaluate it at U = 0 or 1; None: not found yet
        self._defined = True if coefficients is not None and defined is None else defined

    @property
    def by_expression(self) -> bool:
        """Whether the row is its expression's (not coefficients given, as for two edits)."""
        return self._given is None

    @property
    def coefficients(self) -> list[sympy.Expr]:
        if self._coefficients is None:
            self._coefficients, self._defined = substituted(self.expr, self.unknowns)
        return self._coefficients

    @property
    def known_undefined(self) -> bool:
        return self._defined is False

    def evaluated(self) -> None:
        """The fast evaluation went through: a polynomial in the unknowns, nothing undefined."""
        if self._defined is None:
            self._defined = True

    @property
    def defined(self) -> bool:
        """Whether sympy can evaluate the row at U = 0 and the unit vectors (not atan2(F, F))."""
        if self._defined is None:
            if self._coefficients is None and polynomial_in(as_expr(self.expr), set(self.unknowns)):
                self._defined = True  # nothing undefined comes of numbers in a polynomial
            else:
                self._coefficients, self._defined = substituted(self.expr, self.unknowns)
        return self._defined


UNDEFINED = (sympy.nan, sympy.zoo, sympy.oo, -sympy.oo)


def substituted(expr: sympy.Expr, unknowns: list[sympy.Symbol]) -> tuple[list[sympy.Expr], bool]:
    """The coefficients by substitution, and whether they are all defined."""
    zero = {u: 0 for u in unknowns}
    undefined = [sympy.Integer(0)] * (len(unknowns) + 1)
    try:
        rest = expr.xreplace(zero)
        coefficients = [expr.xreplace({**zero, u: 1}) - rest for u in unknowns]
    except (TypeError, ValueError, ZeroDivisionError):  # sympy: atan2(0, 0) compared
        return undefined, False
    if any(as_expr(c).has(*UNDEFINED) for c in [*coefficients, rest]):
        return undefined, False
    return [*coefficients, rest], True


def polynomial_in(expr: sympy.Expr, unknowns: set[sympy.Symbol], seen: set | None = None) -> bool:
    """Whether the unknowns appear only in sums, products and non-negative integer powers,
    and nothing undefined (nan, ∞) appears; a shared subexpression is looked at once."""
    seen = set() if seen is None else seen
    if expr in seen:
        return True
    seen.add(expr)
    if expr.is_Add or expr.is_Mul:
        return all(polynomial_in(a, unknowns, seen) for a in expr.args)
    if expr.is_Pow and expr.args[1].is_Integer and int(expr.args[1]) >= 0:
        return polynomial_in(expr.args[0], unknowns, seen)
    if expr.is_Atom:
        return expr not in UNDEFINED
    return not any(s in unknowns for s in expr.free_symbols) and not expr.has(*UNDEFINED)


def _leading_one(v: list[int]) -> tuple[int, ...]:
    """``v`` scaled so that its first non-zero entry is 1 (``v`` not zero)."""
    k = pow(next(x for x in v if x % PRIME), -1, PRIME)
    return tuple(x * k % PRIME for x in v)


class Echelon:
    """The reference rows at one point, row-reduced once over F_p, so that each equation is
    tested by one reduction against them.

    ``spans(v)`` says whether ``v`` is a combination of the rows: by its products with a
    basis of the rows' null space where that basis is small (a chain's 48 rows in 49
    columns have one null vector: one product of 49 terms in Python, where a reduction in
    flint converts 97 values), else by the reduced rows. ``needed(v)`` says which rows every
    such combination uses: the rows outside all dependencies among the rows (those whose
    coefficient is unique) with a non-zero coefficient — for which the reduction is done
    again, once, recording how (:meth:`_record`).
    """

    def __init__(self, rows: list[list[int]], width: int):
        self.rows, self.width, self.size = rows, width, len(rows)
        self.pivots: list[int] = []  # the pivot column of each basis row
        self.basis: nmod_mat | None = None  # the reduced rows (m × width, the zero ones last)
        self.null: list[tuple[tuple[int, ...], tuple[int, ...]]] = []  # the null space's
        # basis, each vector by its non-zero entries: (columns, values)
        self._transform: nmod_mat | None = None  # each as a combination of the rows (r × m)
        self._dependent: set[int] = set()  # rows with a non-zero coefficient in a dependency
        self._recorded = False
        lines = []
        if rows and width:
            reduced, rank = matrix(rows, width).rref()
            entries = reduced.entries()  # nmod values: tested, and converted only where needed
            lines = [entries[k * width : (k + 1) * width] for k in range(rank)]
            self.pivots = [next(j for j, x in enumerate(line) if x) for line in lines]
            if rank:
                self.basis = reduced
        nullity = width - self.rank
        self._by_null = nullity * width <= 3 * (self.rank + width)  # the cheaper way
        if self._by_null:
            self.null = self._null_space(lines)

    def _null_space(self, lines: list) -> list[tuple[tuple[int, ...], tuple[int, ...]]]:
        """A basis of the null space from the reduced rows: per free column f, x_f = 1 and
        x_p = -R[k, f] at the pivot p of each row k (then R·x = 0), by its non-zero
        entries."""
        pivots, out = set(self.pivots), []
        for f in range(self.width):
            if f not in pivots:
                pairs = zip(self.pivots, lines, strict=True)
                entries = [(p, -int(line[f]) % PRIME) for p, line in pairs]
                nonzero = [(p, x) for p, x in entries if x] + [(f, 1)]
                out.append((tuple(p for p, _ in nonzero), tuple(x for _, x in nonzero)))
        return out

    def __getstate__(self) -> dict:
        """Picklable (a key's scene goes to spawned workers): its matrices as entries."""
        state = dict(self.__dict__)
        for name in ("basis", "_transform"):
            m = state[name]
            if m is not None:
                state[name] = (m.nrows(), m.ncols(), [int(x) for x in m.entries()])
        return state

    def __setstate__(self, state: dict) -> None:
        for name in ("basis", "_transform"):
            if state[name] is not None:
                rows, width, flat = state[name]
                state[name] = nmod_mat(rows, width, flat, PRIME)
        self.__dict__.update(state)

    def _record(self) -> None:
        """The reduction of the rows beside the identity: each basis row as a combination
        of the rows, and the rows in a dependency (the left block is :attr:`basis` again:
        the reduced row echelon form is unique)."""
        self._recorded = True
        m, width = self.size, self.width
        if not m:
            return
        augmented = [[*row, *(int(i == k) for k in range(m))] for i, row in enumerate(self.rows)]
        reduced, rank = matrix(augmented, width + m).rref()
        flat = [int(x) for x in reduced.entries()]
        lines = [flat[k * (width + m) : (k + 1) * (width + m)] for k in range(rank)]
        r = len(self.pivots)
        self._dependent = {i for line in lines[r:] for i, x in enumerate(line[width:]) if x}
        if r:
            self._transform = nmod_mat(r, m, [x for line in lines[:r] for x in line[width:]], PRIME)

    def combination(self, v: list[int]) -> list[int] | None:
        """Coefficients c with c·rows = v, or None if v is not a combination of the rows."""
        if not self._recorded:
            self._record()
        if self.basis is None or self._transform is None:
            return None if any(v) else [0] * self.size
        if not self.spans(v):
            return None
        d = nmod_mat(1, len(self.pivots), [v[p] for p in self.pivots], PRIME)
        return [int(x) for x in (d * self._transform).entries()]

    def spans(self, v: list[int]) -> bool:
        if not self._by_null:
            return not any(self.residual(v))
        for columns, values in self.null:
            taken = itemgetter(*columns)(v)
            if (sum(map(mul, taken, values)) if len(columns) > 1 else taken) % PRIME:
                return False
        return True

    @property
    def rank(self) -> int:
        return len(self.pivots)

    def residual(self, v: list[int]) -> list[int]:
        """What is left of ``v`` after taking out its combination of the basis rows."""
        if self.basis is None:
            return list(v)
        taken = [v[p] for p in self.pivots] + [0] * (self.size - self.rank)
        d = nmod_mat(1, self.size, taken, PRIME)
        return [(b - int(a)) % PRIME for a, b in zip((d * self.basis).entries(), v, strict=True)]

    def needed(self, v: list[int]) -> list[int]:
        c = self.combination(v) or []
        return [i for i, x in enumerate(c) if x and i not in self._dependent]


@dataclass
class Sample:
    point: FieldPoint | FloatPoint
    reference: list[list]
    approximate: bool
    echelon: Echelon | None = None  # exact mode: the reference rows reduced, made when needed
    scaled: dict[tuple[int, ...], list[int]] | None = None  # exact: rows by their multiple
    # with a leading 1 (ModularBackend.multiples), made when needed
    without: dict[int, tuple[Echelon, Echelon, bool]] = field(default_factory=dict)  # per row
    left_rank: int | None = None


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
        self.index = {u: j for j, u in enumerate(unknowns)}
        self.reference = [self.row(e) for e in reference]
        self.seed = seed
        self._samples: dict[tuple[int, int], Sample] = {}
        self._values: dict[tuple[Any, sympy.Expr], tuple[list[Any], bool, bool]] = {}

    @functools.cached_property
    def undefined(self) -> bool:
        """Whether a reference row cannot be evaluated at U = 0 and the unit vectors (no
        verdict then). Asked after the first sample point's rows: a row evaluated there in
        one pass is a polynomial in the unknowns, defined (:meth:`Row.evaluated`), so only
        the others are walked."""
        try:
            self.sample(0, 0)
        except Resample:
            pass
        return not all(r.defined for r in self.reference)

    def row(self, expr: sympy.Expr) -> Row:
        """The coefficient row of an equation (its coefficients are made when asked for)."""
        return Row(expr, self.unknowns)

    def values(self, point: Any, row: Row) -> list[Any]:
        """The row's coefficients at a point (raises :class:`Resample` where undefined).

        Kept per point and expression: membership, coverage and the undetermined
        unknowns each ask for the same student rows.
        """
        return self._row(point, row)[0]

    def _row(self, point: Any, row: Row) -> tuple[list[Any], bool]:
        """The values and whether linear by structure; the point is marked approximate if
        they rest on a value the field cannot represent (kept with them)."""
        key = (point, row.expr)  # the point itself, not its id: a point given up on (a
        # Resample) is freed, and a new one could have its id and find its values here
        hit = self._values.get(key) if row.by_expression else None
        if hit is None:
            outer, point.approximate = point.approximate, False
            try:
                values, linear = self.backend.row(point, row, self.index)
            finally:
                inner, point.approximate = point.approximate, outer or point.approximate
            hit = (values, linear, inner)
            if row.by_expression:
                self._values[key] = hit
        point.approximate = point.approximate or hit[2]
        return hit[0], hit[1]

    def sample(self, slot: int, attempt: int) -> Sample:
        key = (slot, attempt)
        if key not in self._samples:
            point = self.backend.point(f"{self.seed}/{SLOTS[slot]}/{attempt}")
            rows = [self.values(point, r) for r in self.reference]
            self._samples[key] = Sample(point, rows, point.approximate)
        return self._samples[key]

    def evaluate(self, row: Row, slot: int) -> tuple[Sample, list[Any], bool]:
        """The row at a point of this slot where everything is defined; and whether linear."""
        for attempt in range(ATTEMPTS):
            try:
                s = self.sample(slot, attempt)
                s.point.approximate = False
                values, linear = self._row(s.point, row)
                if not linear:  # not linear by its structure: is it at this point?
                    total = s.point.value(row.expr)
                    terms = [
                        v * s.point.value(u) for v, u in zip(values, self.unknowns, strict=False)
                    ]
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
        for slot in range(len(SLOTS)):
            try:
                s, values, linear = self.evaluate(row, slot)
            except Resample:
                return Membership("undefined" if row.defined else "nonlinear")
            if not row.defined:  # a linear expression is defined everywhere (asked after the
                return Membership("nonlinear")  # evaluation, which tells a polynomial's)
            if not linear:
                return Membership("nonlinear")
            approximate = approximate or s.approximate or s.point.approximate
            found.append((s, values))
        if all(not any(v) for _, v in found):
            return Membership("zero", approximate=approximate)
        spans = [self.backend.spans(s, v, self.width) for s, v in found]
        if spans[0] != spans[1]:
            return Membership("disagree", approximate=approximate)
        if not spans[0]:
            return Membership("not_in_span", approximate=approximate)
        (first, v0), rest = found[0], found[1:]
        for i in self.backend.multiples(first, v0):
            if all(self.backend.proportional(s.reference[i], v) for s, v in rest):
                return Membership("in_span", proportional_to=i, approximate=approximate)
        involved = self.backend.needed(found[0][0], found[0][1], self.width)
        return Membership("in_span", involved=involved, approximate=approximate)

    def explains(self, row: Row, index: int, replacement: Row, also: dict | None = None) -> int:
        """How well an edit of reference row ``index`` explains ``row``: 2 if ``row`` is the
        edited equation rescaled, 1 if it lies in the span of the reference so edited, else 0.
        ``also`` replaces further rows (index -> Row) in the same edit.

        A wrong equation that does is explained by the edit (a mistake of the
        reference equation it aimed at); tested at both points, like membership.
        """
        strength = 2
        for slot in range(len(SLOTS)):
            try:
                s, values, linear = self.evaluate(row, slot)
                edited = self.values(s.point, replacement)
            except Resample:
                return 0
            if not linear or not any(edited):
                return 0
            if self.backend.proportional(edited, values):  # the edited equation, rescaled
                continue
            strength = 1
            if not also:
                if not self.backend.replaced_spans(s, index, edited, values, self.width):
                    return 0
                continue
            rows = [*s.reference[:index], edited, *s.reference[index + 1 :]]
            for j, other in also.items():
                rows[j] = self.values(s.point, other)
            if not self.backend.edited_spans(s, rows, values, self.width):
                return 0
        return strength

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
            found = self._rows_at(slot, rows)
            if found is None:
                return [False] * len(self.reference)
            s, a = found
            r = self.backend.rank
            base = r(a, self.width)
            for i, ref in enumerate(s.reference):
                covered[i] = covered[i] and r([*a, ref], self.width) == base
        return covered

    def _rows_at(self, slot: int, rows: list[Row]) -> tuple[Sample, list[Any]] | None:
        """A sample point of ``slot`` where every one of ``rows`` is defined, and their
        values there; None if there is none."""
        for attempt in range(ATTEMPTS):
            try:
                s = self.sample(slot, attempt)
                return s, [self.values(s.point, r) for r in rows]
            except Resample:
                continue
        return None

    def contradictory(self) -> bool:
        """Whether the reference equations contradict each other: 0 = c ≠ 0 lies in their
        span (more independent equations than unknowns — a support missing, friction at its
        maximum where slip is not impending). Then every equation would be a combination,
        so none can be judged. At both slots (a special point may lose rank)."""
        found = []
        for slot in range(len(SLOTS)):
            for attempt in range(ATTEMPTS):
                try:
                    s = self.sample(slot, attempt)
                    b, width = self.backend, self.width
                    found.append(b.reference_rank(s, width) > b.coefficient_rank(s, width))
                    break
                except Resample:
                    continue
        return len(found) == len(SLOTS) and all(found)

    def reference_rank(self) -> int:
        """The number of independent reference equations (the larger rank of the two slots)."""
        ranks = [0]
        for slot in range(len(SLOTS)):
            for attempt in range(ATTEMPTS):
                try:
                    s = self.sample(slot, attempt)
                    ranks.append(self.backend.reference_rank(s, self.width))
                    break
                except Resample:
                    continue
        return max(ranks)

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
                    a = [self.values(point, r)[:-1] for r in rows]
                    break
                except Resample:
                    continue
            else:
                raise Resample(f"undefined at {ATTEMPTS} sample points")
            free.update(self.backend.undetermined(a, n))
        return sorted(free)
