"""The direction a student projected on: a body's reference rows combined ``Σ cᵢ·rᵢ``.

A student who resolves forces normal to an incline, or along e_r and e_θ,
writes a combination of the reference's x and y rows with direction cosines
as factors. :func:`multipliers` finds those factors exactly from the
coefficients of the unknowns and accelerations; :func:`projected_equation`
builds the reference equation along that direction term by term (each force's
component along it), so the candidate mistakes can be made along the
student's own direction and a slip such as ``N = m*g`` (the weight's magnitude
where its component along the normal belongs) is named.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import sympy

from ..deadline import OutOfTime, step_limit
from ..field import FieldPoint, Resample
from ..mechanics import Mechanics
from ..mechanics.dimensions import DIMENSIONLESS, LENGTH
from ..mechanics.mistakes import Editing, Mistake, candidate_mistakes
from ..mechanics.newton_euler import ReferenceEquation, Term
from ..mechanics.symbols import coordinate_symbol
from ..mechanics.trig import pythagorean
from .engine import ATTEMPTS
from .references import PreparedReference

MAX_SUBSETS = 12  # square subsystems tried when the student's coefficients disagree


@dataclass(frozen=True)
class Projection:
    """A combination of reference rows: their factors and the equation it makes."""

    multipliers: dict[int, sympy.Expr]
    equation: ReferenceEquation


def linear_atoms(prepared: PreparedReference) -> list[sympy.Symbol]:
    """What every equation of motion is linear in: unknown forces and accelerations."""
    return [*prepared.unknowns, *prepared.accelerations]


def coefficient_system(
    target: sympy.Expr, rows: dict[int, sympy.Expr], prepared: PreparedReference
) -> tuple[sympy.Matrix, sympy.Matrix, int]:
    """``A·c = b``: one line per unknown or acceleration, then the rest (state only), with
    the rows and the target reduced to the free coordinates. Also the number of atom lines."""
    reduced = [prepared.prepare(rows[i], instant=False)[0] for i in rows]
    goal = prepared.prepare(target, instant=False)[0]
    atoms = [
        a
        for a in dict.fromkeys(linear_atoms(prepared))
        if any(a in e.free_symbols for e in [*reduced, goal])
    ]

    def coefficients(e: sympy.Expr) -> list[sympy.Expr]:
        e = sympy.expand(e)
        return [e.coeff(a) for a in atoms] + [e.xreplace({a: 0 for a in atoms})]

    columns = [coefficients(e) for e in reduced]
    a = sympy.Matrix(len(atoms) + 1, len(rows), lambda r, c: columns[c][r])
    return a, sympy.Matrix(coefficients(goal)), len(atoms)


def sample_values(a: sympy.Matrix, prepared: PreparedReference) -> list[list] | None:
    """The entries of ``a`` at a sample point of the scene (in its field)."""
    tester = prepared.tester
    for attempt in range(ATTEMPTS):
        try:
            point = tester.sample(0, attempt).point
            return [[tester.backend.coefficient(point, e) for e in a.row(r)] for r in range(a.rows)]
        except Resample:
            continue
    return None


def square_subsystems(a: sympy.Matrix, lines: list[int], prepared: PreparedReference):
    """Sets of ``a.cols`` independent lines among ``lines`` (at a sample point), at most
    :data:`MAX_SUBSETS`; the first found first."""
    values = sample_values(a, prepared)
    if values is None:
        return
    backend, found = prepared.tester.backend, 0
    for subset in itertools.combinations(lines, a.cols):
        if backend.rank([values[i] for i in subset], a.cols) == a.cols:
            yield list(subset)
            found += 1
            if found == MAX_SUBSETS:
                return


def solve(
    a: sympy.Matrix, b: sympy.Matrix, subset: list[int], moving: set[sympy.Symbol]
) -> list[sympy.Expr] | None:
    """The factors from a square subsystem (by Cramer's rule: each a ratio of determinants,
    polynomials in the sines and cosines), each with sin² + cos² = 1 used and cancelled
    (:func:`~fbdcheck.mechanics.trig.pythagorean`; trigsimp only where that does not apply);
    None where one of them changes with a ``moving`` symbol (a rate, an acceleration, an
    unknown: no direction), found in the field before any is tidied."""
    square = a.extract(subset, list(range(a.cols)))
    right = b.extract(subset, [0])
    determinant = sympy.expand(square.det(method="berkowitz"))  # Cramer: no nested fractions
    raw = []
    for j in range(a.cols):
        replaced = square.copy()
        replaced[:, j] = right
        raw.append(sympy.expand(replaced.det(method="berkowitz")) / determinant)
    if any(changes_with(c, moving) for c in raw):
        return None
    return [tidy(c) for c in raw]


def changes_with(expr: sympy.Expr, symbols: set[sympy.Symbol]) -> bool:
    """Whether ``expr`` takes another value when ``symbols`` do, the others kept: at two
    seeded points of F_p (a difference found is exact; none found, it is taken not to)."""
    present = expr.free_symbols & symbols
    if not present:
        return False
    for attempt in range(2):
        seed = f"projection/moving/{attempt}"
        here = FieldPoint(seed)
        moved = FieldPoint(seed, {x: here.random(("moved", x)) for x in present})
        try:
            if here.value(expr) != moved.value(expr) and not (
                here.approximate or moved.approximate
            ):
                return True
        except Resample:
            continue
    return False


def tidy(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` exactly tidied, the same on every run (no time limit decides its form)."""
    found = pythagorean(expr)
    return found if found is not None else sympy.factor(sympy.trigsimp(expr))


def multipliers(
    target: sympy.Expr, rows: dict[int, sympy.Expr], prepared: PreparedReference
) -> dict[int, sympy.Expr] | None:
    """Factors with ``target = Σ cᵢ·rows[i]`` on the motion (checked mod p), or None — and
    None where they are no direction (they hold rates, accelerations or unknowns)."""
    a, b, _ = coefficient_system(target, rows, prepared)
    moving = set(linear_atoms(prepared)) | rates_of(prepared)
    for subset in square_subsystems(a, list(range(a.rows)), prepared):
        solved = solve(a, b, subset, moving)
        if solved is None:
            return None
        found = dict(zip(rows, solved, strict=True))
        if any(c.free_symbols & moving for c in found.values()):
            return None
        rest = target - sum((c * rows[i] for i, c in found.items()), sympy.Integer(0))
        if prepared.tester.is_zero(prepared.prepare(rest, instant=False)[0]):
            return found
        return None  # an exact combination is unique where the rows are independent
    return None


def directions(
    target: sympy.Expr, rows: dict[int, sympy.Expr], prepared: PreparedReference
) -> list[dict[int, sympy.Expr]]:
    """The combinations of ``rows`` a wrong equation may project on: factors matching its
    coefficients of the unknowns and accelerations and its state-only rest in every way a
    square subsystem of them allows (the slip may be in any one of them) — directions
    only: factors free of rates, accelerations and unknowns."""
    a, b, _ = coefficient_system(target, rows, prepared)
    moving = set(linear_atoms(prepared)) | rates_of(prepared)
    out: list[dict[int, sympy.Expr]] = []
    for subset in square_subsystems(a, list(range(a.rows)), prepared):
        solved = solve(a, b, subset, moving)
        if solved is None:
            continue
        factors = dict(zip(rows, solved, strict=True))
        geometric = all(not c.free_symbols & moving for c in factors.values())
        geometric = geometric and of_lengths_and_angles(factors, prepared)
        if geometric and sum(1 for c in factors.values() if c != 0) > 1 and factors not in out:
            out.append(factors)
    return out


def of_lengths_and_angles(factors: dict[int, sympy.Expr], prepared: PreparedReference) -> bool:
    """Whether the factors' ratios hold lengths and angles only, as a direction's cosines do
    (an incline's [sin β, cos β], a member's [3, 4]/5, a cable's [a, h], a turning rod's
    [-sin(Ω·t), cos(Ω·t)]: inside a function anything goes): not a mass, a stiffness or
    g — ``[1, -2*k*(x - l0)/(m*g)]`` is no direction but a weight's
    component made to cancel a sign slip in the spring's. A symbol of no known dimension
    is let through (a scene written in numbers is not checked)."""
    nonzero = [c for c in factors.values() if c != 0]
    dimensions = prepared.mech.dimensions
    ratios = [sympy.cancel(c / nonzero[0]) for c in nonzero[1:]]
    symbols = set().union(*(outside_functions(r) for r in ratios))
    return all(dimensions.symbols.get(s) in (None, LENGTH, DIMENSIONLESS) for s in symbols)


def outside_functions(expr: sympy.Expr) -> set[sympy.Symbol]:
    """The symbols of ``expr`` not inside a function's argument (an argument is a
    dimensionless whole: ``tan(Omega*t)`` turns with the rod, a direction).

    >>> a, b, w, t = sympy.symbols("a b w t")
    >>> sorted(outside_functions(a / b * sympy.tan(w * t)), key=str)
    [a, b]
    """
    if isinstance(expr, sympy.Symbol):
        return {expr}
    if isinstance(expr, sympy.Function):
        return set()
    return set().union(*(outside_functions(a) for a in expr.args))


def rates_of(prepared: PreparedReference) -> set[sympy.Symbol]:
    """The coordinates' rates: a direction depends on where the body is, never on how fast
    it moves (nor on the unknowns)."""
    model = prepared.mech.model
    return {coordinate_symbol(q, 1) for q in model.coordinates} | set(model.speeds)


def projected_equation(
    reference: list[ReferenceEquation],
    factors: dict[int, sympy.Expr],
    about: tuple[str, tuple[sympy.Expr, ...]] | None = None,
) -> ReferenceEquation:
    """``Σ cᵢ·reference[i]`` term by term: each force's, couple's and inertia term's
    contributions summed (a force's component along the direction). ``about`` (a point's
    name and position): the combination is a body's moments about that point, its force
    rows' inertia terms part of the transport term m·r_PC × a_C."""
    sums: dict[tuple[str, str], sympy.Expr] = {}
    forces = {}
    for i, c in factors.items():
        moved = about is not None and reference[i].kind.is_force
        for t in reference[i].terms:
            role = "transport" if moved and t.role == "inertia" else t.role
            key = (role, t.name)
            sums[key] = sums.get(key, sympy.Integer(0)) + c * t.expr
            forces[key] = t.force
    terms = [Term(role, name, brief(e), forces[role, name]) for (role, name), e in sums.items()]
    accelerations = frozenset().union(*(reference[i].accelerations for i in factors))
    if about is not None:
        m = next(reference[i] for i in factors if reference[i].kind.is_moment)
        terms = [t for t in terms if t.expr != 0 or t.role == "inertia"]  # as the reference's
        name, position = about
        equation = ReferenceEquation(m.body, m.kind, name, terms, accelerations, position)
        equation.impulsive = m.impulsive
        return equation
    first = reference[next(iter(factors))]
    return ReferenceEquation(
        first.body, first.kind, first.point, terms, accelerations, first.origin
    )


def brief(expr: sympy.Expr) -> sympy.Expr:
    """A projected term as short as a brief trigsimp makes it (``N``, not
    ``N*sin(beta)**2 + N*cos(beta)**2``)."""
    expr = sympy.expand(expr)
    found = pythagorean(expr)
    if found is not None:
        return found
    try:
        with step_limit(0.3):
            return sympy.factor(sympy.trigsimp(expr))
    except (OutOfTime, Exception):
        return expr


def projected_candidates(
    mech: Mechanics, extended: list[ReferenceEquation], is_zero: Callable[[sympy.Expr], bool]
) -> Iterator[Mistake]:
    """The candidate mistakes of the projected equation (the last of ``extended``), and
    one that only a projection has: a force along one reference axis whose magnitude is
    written where its component along the student's direction belongs (``N = m*g``
    normal to an incline)."""
    row = len(extended) - 1
    for m in candidate_mistakes(mech.model, mech.reduction, extended, row, is_zero):
        if m.detail == "magnitude" and m.correct is not None and m.written is not None:
            if is_zero(m.written - m.correct) or is_zero(m.written + m.correct):
                continue  # along this direction the magnitude is the term: a sign slip at most
        yield m
    editing = Editing(mech.model, mech.reduction, extended, row, is_zero)
    for t in extended[row].terms:
        if t.role != "force" or t.force is None or t.expr == 0:
            continue
        components = [mech.reduction.reduce(c) for c in t.force.vector]
        nonzero = [c for c in components if c != 0]
        if (
            len(nonzero) == 1
            and not is_zero(t.expr - nonzero[0])
            and not is_zero(t.expr + nonzero[0])
        ):
            for size in (nonzero[0], -nonzero[0]):
                yield editing.misread("mass_for_weight", t, size, detail="magnitude")
