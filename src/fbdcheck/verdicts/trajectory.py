"""Answers on a trajectory: right where the known first integrals keep their initial values.

With an ``initial:`` state, a first integral E — the energy T + V of a conservative scene,
the Jacobi integral of one driven at a prescribed rate (:func:`energy_integrals`), or an
energy or momentum equation of the student's that was found correct with its constant —
keeps its initial value on the motion, so the motion lies in the level set
{E = E(initial)}. An answer whose difference from the reference vanishes on that set holds
on the trajectory from the initial state: a sufficient condition, and an exact one when
the set is one-dimensional (one degree of freedom: the remainder of the difference modulo
θ'² = f(θ) must vanish). Each integral is a candidate until the rank test finds its rate
in the span of the equations of motion (EQ 17 = EQ 18) and its value at ``initial:``
fixed; a scene where a damper or friction does work has none.

The test is the rank test at random points *of the level set*: integrals linear in a rate
(momentum) are solved for it exactly; for one quadratic in a rate s (the energy) every
other state variable is random and s is each root of E = E(initial) in F_p, where the
discriminant has a square root (half the points). Both roots, at two independent points,
must put the answer in the span of the reference; nothing else is accepted.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import sympy

from ..field import INV2, PRIME, FieldPoint, Resample, field_square_root, inverse
from ..mechanics.energy import energy_integrals
from ..mechanics.symbols import TIME_SYMBOL, coordinate_symbol
from .engine import ATTEMPTS, SLOTS, RankTester, Row, rank
from .equations import EquationVerdict
from .references import PreparedReference, at_state

ON_TRAJECTORY = "on the trajectory from the initial state"


@dataclass
class Integral:
    """A first integral: ``residual`` (prepared: reduced, at the instant) is zero on the
    motion from the initial state."""

    label: str
    residual: sympy.Expr


@dataclass
class OnTrajectory:
    """Whether an answer holds on the level set: ``holds``, ``fails``, ``undecided``, or
    ``unused`` (no integral involves a rate the instant leaves free). ``exact``: the set is
    one-dimensional, so ``fails`` means it fails on the trajectory."""

    status: str
    exact: bool = False
    reason: str = ""
    integrals: tuple[str, ...] = ()


def state_symbols(prepared: PreparedReference) -> set[sympy.Symbol]:
    """The free coordinates and their rates not fixed by the instant, and time."""
    red, fixed = prepared.mech.reduction, set(prepared.instant)
    out = {TIME_SYMBOL}
    for q in prepared.mech.model.coordinates:
        out |= {coordinate_symbol(q, k) for k in (0, 1)} - set(red.substitutions) - fixed
    return out


def verified(prepared: PreparedReference, label: str, expr: sympy.Expr) -> Integral | None:
    """``expr`` as an integral if its rate vanishes on every motion (the rank test, exact)
    and its value at ``initial:`` is fixed by it; otherwise None."""
    red, initial = prepared.mech.reduction, prepared.mech.model.initial
    if not initial:
        return None
    reduced = red.reduce(prepared.in_coordinates(expr))  # a student's speeds in rates
    if TIME_SYMBOL in reduced.free_symbols:  # cos(Ωt)² + sin(Ωt)², or time itself
        if not prepared.tester_for(mode="exact").is_zero(reduced.diff(TIME_SYMBOL)):
            return None  # its initial value would need the initial time
        reduced = reduced.xreplace({TIME_SYMBOL: 0})
    found = prepared.membership(red.derivative(reduced), instant=False, mode="exact")
    if found.status not in ("in_span", "zero") or found.approximate:
        return None
    start = at_state(reduced, initial)
    everything = state_symbols(prepared) | set(prepared.instant)
    if start.free_symbols & everything:
        return None  # initial: does not fix every coordinate and rate it depends on
    return Integral(label, prepared.prepare(reduced - start)[0])


def known_integrals(
    prepared: PreparedReference, verdicts: list[EquationVerdict] | None = None, scene: bool = True
) -> list[Integral]:
    """The first integrals that hold: the scene's energy integrals and its momenta along the
    axes (with ``scene``; each kept only where the rank test finds its rate in the span),
    then the student's first integrals found correct (an energy or momentum equation)."""
    mech = prepared.mech
    candidates = []
    if scene:
        candidates = energy_integrals(mech.model, mech.reduction) + momenta(prepared)
    for v in verdicts or []:
        if v.first_integral and v.correct and v.parsed.lhs is not None:
            candidates.append((f"equation {v.index}", v.parsed.lhs - v.parsed.rhs))
    found = (verified(prepared, label, e) for label, e in candidates)
    return [i for i in found if i is not None]


def momenta(prepared: PreparedReference) -> list[tuple[str, sympy.Expr]]:
    """The total momentum Σ m·v_C along each axis of N, as a candidate integral (a cart and
    its pendulum along the track: no horizontal force acts on the two)."""
    model, red = prepared.mech.model, prepared.mech.reduction
    if model.impact is not None:
        return []
    out = []
    for k, axis in zip(range(model.dimension), "xyz", strict=False):
        total = sum(
            (
                b.mass * red.derivative(red.reduce(model.points[b.center][k]))
                for b in model.bodies.values()
                if b.center in model.points
            ),
            sympy.Integer(0),
        )
        if total != 0:
            out.append((f"the momentum along {axis}", total))
    return out


_SCENE_INTEGRALS: weakref.WeakKeyDictionary[PreparedReference, list[Integral]] = (
    weakref.WeakKeyDictionary()
)


def scene_integrals(prepared: PreparedReference) -> list[Integral]:
    """The scene's own first integrals that hold (:func:`known_integrals`), found once."""
    if prepared not in _SCENE_INTEGRALS:
        _SCENE_INTEGRALS[prepared] = known_integrals(prepared)
    return _SCENE_INTEGRALS[prepared]


def on_the_motion(
    prepared: PreparedReference, residual: sympy.Expr, integrals: list[Integral] | None = None
) -> str | None:
    """How an equation not right for every state (``residual`` = lhs − rhs) stands on the
    trajectory from ``initial:``, by ``integrals`` (the scene's own by default): a rod's
    radial equation with θ'² = 3·g·sin θ/L from its energy put in ``holds``; the energy
    integral times ``Ox`` holds whatever the unknowns are, ``vacuous``; otherwise None
    (what the level set leaves undecided is not claimed)."""
    integrals = scene_integrals(prepared) if integrals is None else integrals
    if not integrals or not _holds(prepared, integrals, residual):
        return None
    return "vacuous" if _holds(prepared, integrals, shifted(prepared, residual)) else "holds"


def _holds(prepared: PreparedReference, integrals: list[Integral], residual: sympy.Expr) -> bool:
    """Whether ``residual`` vanishes on the level set, as written or with the given values'
    numbers standing for their symbols."""
    if on_trajectory(prepared, integrals, residual).status == "holds":
        return True
    if not prepared.mech.model.given_values:
        return False
    return on_trajectory(prepared, integrals, residual, values=True).status == "holds"


def with_their_integrals(prepared: PreparedReference, verdicts: list[EquationVerdict]) -> None:
    """The wrong equations tried once more on the trajectory, with the student's own first
    integrals found correct beside the scene's (a cart's momentum ``X' = …`` and the energy:
    a rod's equation with both rates put in, right on the motion). One that holds there is
    made ``combination`` on the trajectory, in place; nothing else changes."""
    theirs = known_integrals(prepared, verdicts, scene=False)
    if not theirs:
        return
    integrals = scene_integrals(prepared) + theirs
    for v in verdicts:
        if v.verdict != "wrong" or v.kinematic or v.parsed.lhs is None or v.row is None:
            continue
        if on_the_motion(prepared, v.parsed.lhs - v.parsed.rhs, integrals) != "holds":
            continue  # not there, or 0 = 0 there whatever the unknowns: left as it was
        used = ", ".join(i.label for i in theirs)
        v.verdict, v.reason = "combination", f"{ON_TRAJECTORY} (with {used})"
        v.on_trajectory, v.row = True, None


def shifted(prepared: PreparedReference, residual: sympy.Expr) -> sympy.Expr:
    """``residual`` with every unknown and acceleration moved by a constant: an equation
    that holds on the trajectory both ways says nothing of them there (``(θ'² − f)·Ox = 0``,
    0 = 0 on the level set), one that holds only as written does."""
    moved = [*prepared.unknowns, *prepared.accelerations]
    return residual.xreplace({s: s + 7 for s in moved})


def on_trajectory(
    prepared: PreparedReference,
    integrals: list[Integral],
    difference: sympy.Expr,
    values: bool = False,
) -> OnTrajectory:
    """Whether ``difference`` (quantity − answer) vanishes on the level set of
    ``integrals``: ``holds`` there (so on the trajectory), ``fails``, or ``undecided``.
    With ``values``, the problem's given values stand for their symbols everywhere (the
    reference, the integrals, the answer): an answer written with the numbers."""
    tester = prepared.tester_for(values=values, mode="exact")
    if values:
        given = prepared.mech.model.given_values
        integrals = [Integral(i.label, i.residual.xreplace(given)) for i in integrals]
    rates = sorted((s for s in state_symbols(prepared) if s.name.endswith("'")), key=str)
    exprs = [r.expr for r in tester.reference] + [prepared.prepare(difference, values)[0]]
    level = LevelSet(tester, rates, integrals, exprs)
    level.solve_linear()
    level.pick_quadratic()
    if not level.used:  # the instant fixes the rates: the answer is judged there alone
        return OnTrajectory("unused")
    left = set().union(*(e.free_symbols for e in level.exprs)) & state_symbols(prepared)
    if level.quadratic is not None:
        left.discard(level.quadratic[1])
    exact, used = len(left) <= 1, tuple(level.used)
    seed = f"{prepared.seed}/trajectory"
    sub = RankTester(level.exprs[:-1], tester.unknowns, seed)
    answer = sub.row(level.exprs[-1])
    if level.quadratic is None:  # momentum integrals only: they are solved for their rates
        found = sub.membership(answer)
        if found.status not in ("in_span", "zero", "not_in_span") or found.approximate:
            return OnTrajectory("undecided", exact, f"the rank test gave {found.status}", used)
        holds = found.status != "not_in_span"
        return OnTrajectory("holds" if holds else "fails", exact, "", used)
    if sub.undefined:
        return OnTrajectory("undecided", exact, "a reference equation cannot be evaluated", used)
    residual, rate = level.quadratic
    status = on_level_set(sub.reference, answer, residual, rate, seed)
    reason = "" if status != "undecided" else "no point of the level set could be evaluated"
    return OnTrajectory(status, exact, reason, used)


class LevelSet:
    """The reference rows and the answer's (``exprs``, the answer last) on the level set:
    rates solved from the integrals linear in them, then one integral quadratic in a rate."""

    def __init__(
        self,
        tester: RankTester,
        rates: list[sympy.Symbol],
        integrals: list[Integral],
        exprs: list[sympy.Expr],
    ):
        self.tester = tester
        self.rates = list(rates)
        self.exprs = exprs
        self.pending = [(i.label, i.residual) for i in integrals]
        self.used: list[str] = []
        self.quadratic: tuple[sympy.Expr, sympy.Symbol] | None = None

    def degree(self, residual: sympy.Expr, rate: sympy.Symbol) -> int | None:
        """The degree of ``residual`` in ``rate``: 0, 1 or 2; None if higher or not a
        polynomial in it (the derivatives are tested for zero in the field)."""
        if rate not in residual.free_symbols:
            return 0
        first = residual.diff(rate)
        second = first.diff(rate)
        if self.tester.is_zero(second):
            return 0 if self.tester.is_zero(first) else 1
        return 2 if self.tester.is_zero(second.diff(rate)) else None

    def solve_linear(self) -> None:
        """Solve each integral linear in a rate for it, exactly, and substitute everywhere."""
        progress = True
        while progress:
            progress = False
            for k, (label, residual) in enumerate(self.pending):
                rate = next((s for s in self.rates if self.degree(residual, s) == 1), None)
                if rate is None:
                    continue
                coefficient = residual.diff(rate).xreplace({rate: 0})
                solution = {rate: -residual.xreplace({rate: 0}) / coefficient}
                self.exprs = [e.xreplace(solution) for e in self.exprs]
                self.pending = [
                    (other, r.xreplace(solution))
                    for j, (other, r) in enumerate(self.pending)
                    if j != k
                ]
                self.rates.remove(rate)
                self.used.append(label)
                progress = True
                break

    def pick_quadratic(self) -> None:
        """The first integral left that is quadratic in a rate (the energy)."""
        for label, residual in self.pending:
            rate = next((s for s in self.rates if self.degree(residual, s) == 2), None)
            if rate is not None:
                self.quadratic = (residual, rate)
                self.used.append(label)
                return


def on_level_set(
    reference: list[Row], answer: Row, residual: sympy.Expr, rate: sympy.Symbol, seed: str
) -> str:
    """``holds`` if ``answer`` is in the span of ``reference`` at both roots of
    ``residual = 0`` for ``rate`` at a point of each slot; ``fails`` if not at one of them;
    ``undecided`` if no point of a slot can be evaluated exactly."""
    for slot in SLOTS:
        for attempt in range(ATTEMPTS):
            try:
                found = _at_roots(f"{seed}/{slot}/{attempt}", reference, answer, residual, rate)
            except Resample:  # no square root of the discriminant here, or a division by 0
                continue
            if found != "holds":
                return found
            break
        else:
            return "undecided"
    return "holds"


def _at_roots(
    seed: str, reference: list[Row], answer: Row, residual: sympy.Expr, rate: sympy.Symbol
) -> str:
    base = FieldPoint(seed)
    r0, r1, r_1 = (base.value(residual.xreplace({rate: k})) for k in (0, 1, -1))
    if base.approximate:
        return "undecided"
    a = ((r1 + r_1) * INV2 - r0) % PRIME  # residual = a·s² + b·s + r0
    b = (r1 - r_1) * INV2 % PRIME
    root = field_square_root((b * b - 4 * a * r0) % PRIME)
    half = inverse(2 * a)
    width = len(answer.coefficients)
    for sign in (1, -1):
        point = FieldPoint(seed, {rate: (sign * root - b) * half})
        rows = [[point.value(c) for c in r.coefficients] for r in reference]
        mine = [point.value(c) for c in answer.coefficients]
        if point.approximate or point.value(residual):
            return "undecided"  # not exact here, or not on the level set after all
        if rank([r[:-1] for r in rows], width - 1) != rank(rows, width):
            return "undecided"  # the reference is inconsistent here: its span proves nothing
        if rank([*rows, mine], width) != rank(rows, width):
            return "fails"
    return "holds"


def rows_on_the_motion(
    prepared: PreparedReference, integrals: list[Integral], exprs: list[sympy.Expr]
) -> list[list[list[int]]] | None:
    """The rows of ``exprs`` (prepared; each the coefficients of the unknowns, then the
    rest) at points of the level set of ``integrals``: at both roots of the quadratic
    integral at a point of each slot, or at a point of each slot when all are linear in
    their rates. None where the level set is not used or a slot has no point that can be
    evaluated exactly on it (nothing is then claimed).

    A rod released from rest: its radial equation with θ'² from the energy put in is, at
    these points, a combination of the reference rows — the rows of the motion it is on.
    """
    tester = prepared.tester_for(mode="exact")
    rates = sorted((s for s in state_symbols(prepared) if s.name.endswith("'")), key=str)
    level = LevelSet(tester, rates, integrals, list(exprs))
    level.solve_linear()
    level.pick_quadratic()
    if not level.used:
        return None
    sub = RankTester(level.exprs, tester.unknowns, f"{prepared.seed}/trajectory/rows")
    out = []
    for slot in range(len(SLOTS)):
        for attempt in range(ATTEMPTS):
            try:
                if level.quadratic is None:
                    sample = sub.sample(slot, attempt)
                    found = None if sample.approximate else [sample.reference]
                else:
                    seed = f"{prepared.seed}/trajectory/rows/{SLOTS[slot]}/{attempt}"
                    found = _rows_at_roots(seed, sub.reference, *level.quadratic)
            except Resample:
                continue
            if found is None:
                return None
            out += found
            break
        else:
            return None
    return out


def _rows_at_roots(
    seed: str, rows: list[Row], residual: sympy.Expr, rate: sympy.Symbol
) -> list[list[list[int]]] | None:
    """``rows`` at the two points of the level set ``residual = 0`` above a point (raises
    :class:`Resample` where the discriminant has no square root); None if not exact."""
    base = FieldPoint(seed)
    r0, r1, r_1 = (base.value(residual.xreplace({rate: k})) for k in (0, 1, -1))
    if base.approximate:
        return None
    a = ((r1 + r_1) * INV2 - r0) % PRIME  # residual = a·s² + b·s + r0
    b = (r1 - r_1) * INV2 % PRIME
    root = field_square_root((b * b - 4 * a * r0) % PRIME)
    half = inverse(2 * a)
    out = []
    for sign in (1, -1):
        point = FieldPoint(seed, {rate: (sign * root - b) * half})
        values = [[point.value(c) for c in r.coefficients] for r in rows]
        if point.approximate or point.value(residual):
            return None
        out.append(values)
    return out


def motion_integrals(
    prepared: PreparedReference, verdicts: list[EquationVerdict]
) -> list[Integral]:
    """The scene's first integrals and the student's own found correct."""
    return scene_integrals(prepared) + known_integrals(prepared, verdicts, scene=False)


def _along(
    prepared: PreparedReference, verdicts: list[EquationVerdict], integrals: list[Integral]
) -> list[sympy.Expr]:
    """The equations right on the trajectory only, prepared — those right there as written:
    one right only with the given values' numbers for their symbols (``9.81`` for g) is a
    row of the motion at those values alone, and would count at random g as independent
    (found by review: g times the radial equation, beside it, passed for the tangential)."""
    out = []
    for v in verdicts:
        if not (v.on_trajectory and v.correct and v.parsed.lhs is not None):
            continue
        residual = v.parsed.lhs - v.parsed.rhs
        if on_trajectory(prepared, integrals, residual).status == "holds":
            out.append(prepared.prepare(residual)[0])
    return out


def undetermined_on_the_motion(
    prepared: PreparedReference, verdicts: list[EquationVerdict], rows: list[Row]
) -> set[int] | None:
    """The columns of the unknowns that ``rows`` (the correct equations' rows for every
    state, and the constraints) with the equations right on the trajectory only leave free
    at some point of the level set; None if that cannot be told."""
    integrals = motion_integrals(prepared, verdicts)
    along = _along(prepared, verdicts, integrals)
    if not along:
        return None
    n = len(prepared.unknowns)
    found = rows_on_the_motion(prepared, integrals, [r.expr for r in rows] + along)
    if found is None:
        return None
    backend = prepared.tester_for(mode="exact").backend
    free: set[int] = set()
    for values in found:
        free |= set(backend.undetermined([v[:n] for v in values], n)) if values else set(range(n))
    return free


def covered_on_the_motion(
    prepared: PreparedReference, verdicts: list[EquationVerdict], rows: list[Row]
) -> list[bool] | None:
    """Per reference row (the Newton–Euler rows, then the constraints), whether it lies in
    the span of ``rows`` with the equations right on the trajectory only, at every point
    of the level set: the key's equations a student's work accounts for on the motion
    (a released rod's radial equation from its energy covers ΣF_x and ΣF_y there). None if
    that cannot be told."""
    integrals = motion_integrals(prepared, verdicts)
    along = _along(prepared, verdicts, integrals)
    if not along:
        return None
    reference = prepared.tester_for(mode="exact").reference
    exprs = [r.expr for r in reference] + [r.expr for r in rows] + along
    found = rows_on_the_motion(prepared, integrals, exprs)
    if found is None:
        return None
    k, width = len(reference), len(prepared.unknowns) + 1
    covered = [True] * k
    for values in found:
        theirs, mine = values[:k], values[k:]
        base = rank(mine, width)
        for i in range(k):
            covered[i] = covered[i] and rank([*mine, theirs[i]], width) == base
    return covered
