"""The mistake search: which single slip in the reference explains a wrong row.

Candidates come from :func:`fbdcheck.mechanics.mistakes.candidate_mistakes`
(each one reference equation edited the way students get it wrong); here they
are prepared as rows once per scene and tested exactly with
:meth:`RankTester.explains`.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import replace

import sympy

from ..deadline import OutOfTime, step_limit
from ..expressions import as_expr
from ..field import Resample
from ..mechanics import ReferenceEquation
from ..mechanics.mistakes import Mistake, candidate_mistakes
from ..mechanics.newton_euler import EquationKind
from .engine import SLOTS, RankTester, Row
from .projection import Projection, directions, projected_candidates, projected_equation
from .references import PreparedReference

PROJECTION_SECONDS = 2.0  # for the directions of one wrong equation and their candidates
PAIR_SECONDS = 2.0  # for the pairs of slips of one wrong equation
PAIR_TARGETS = 2  # reference equations whose pairs of slips are tried
MAX_PAIRS = 3  # pairs reported (several can give the same equation)


def combined(a: Row, b: Row, reference: Row) -> Row:
    """The row of two edits of one reference row: both changes applied."""
    return Row(
        a.expr + b.expr - reference.expr,
        a.unknowns,
        [
            x + y - z
            for x, y, z in zip(a.coefficients, b.coefficients, reference.coefficients, strict=True)
        ],
        a.defined and b.defined,
    )


def edit_key(mistake: Mistake, reference: list[ReferenceEquation]) -> tuple:
    """What a mistake does to the reference: its kind, subject and point with the row it
    edits — or, for one that edits several rows (a misreading of the whole motion, a velocity
    term left out of every equation of a body), the rows it changes and how: the same edit
    whichever of its rows it was made from, so an answer lists it once."""
    named = (mistake.kind, mistake.subject, mistake.point, mistake.detail)
    if not mistake.also:
        return (*named, mistake.row)
    edits = {mistake.row: mistake.residual, **mistake.also}
    return (*named, frozenset((j, edits[j]) for j in edited_rows(mistake, reference)))


def edited_rows(mistake: Mistake, reference: list[ReferenceEquation]) -> list[int]:
    """The reference rows a mistake changes: its own (unless it leaves it as it is, being
    made there for a combination aimed at it) and those it also edits."""
    own = [mistake.row] if mistake.residual != reference[mistake.row].residual else []
    return [*own, *mistake.also]


def once(mistakes: list[Mistake]) -> list[Mistake]:
    """The first of each kind about each subject and point: the search tells the one-rate
    edit from the all-rates one, a student reads one centripetal slip."""
    seen: set[tuple[str, str, str]] = set()
    out = []
    for m in mistakes:
        key = (m.kind, m.subject, m.point)
        if key not in seen:
            seen.add(key)
            out.append(m)
    return out


def numeric_scale(tester: RankTester, row: Row, other: Row) -> bool:
    """Whether ``row`` is ``other`` times one and the same factor at both sample points — a
    number, not a ratio of the scene's symbols, which differs between independent points."""
    ratios = []
    for slot in range(len(SLOTS)):
        try:
            s, values, _ = tester.evaluate(row, slot)
            theirs = tester.values(s.point, other)
        except Resample:
            return False
        j = next((k for k, x in enumerate(theirs) if x), None)
        if j is None or not tester.backend.proportional(theirs, values):
            return False
        ratios.append(tester.backend.ratio(values[j], theirs[j]))
    return tester.backend.equal(ratios[0], ratios[1])


Candidate = tuple[Mistake, Row, dict[int, Row]]  # the mistake, its edited row, rows it also edits


NOT_ABOUT_ANOTHER_POINT = frozenset({"wrong_point", "parallel_axis"})
"""Kinds not read in moments about a point of the student's own: a moment point "other than
the declared" (P is theirs), and I_P for I_C, whose m·d² the force rows' inertia terms
already carry there (the held-out review of stop 34: readings that quoted terms the student
had not written)."""


class MistakeSearch:
    """Finds the mistakes that explain a wrong equation's or answer's row."""

    def __init__(self, prepared: PreparedReference):
        self.prepared = prepared
        self._candidates: dict[int, list[Candidate]] = {}

    def candidates(self, i: int) -> list[Candidate]:
        """The candidate mistakes of reference row ``i`` with their rows, made once per scene.
        An edit of the row alone that leaves it in the reference's span changes nothing (μ·m·g
        for μ·N where N = m·g follows): it is no slip, and beside a real one it would make a
        false pair."""
        if i not in self._candidates:
            prepared = self.prepared
            mech, tester = prepared.mech, prepared.tester
            made = [
                (
                    m,
                    tester.row(prepared.prepare(m.residual)[0]),
                    {j: tester.row(prepared.prepare(e)[0]) for j, e in m.also.items()},
                )
                for m in candidate_mistakes(
                    mech.model, mech.reduction, mech.reference, i, prepared.is_identity
                )
            ]
            self._candidates[i] = [
                (m, row, also)
                for m, row, also in made
                if also or tester.membership(row).status not in ("in_span", "zero")
            ]
        return self._candidates[i]

    def explanations(
        self,
        row: Row,
        targets: list[int],
        correct: Sequence[Row] = (),
        pair_targets: Sequence[int] | None = None,
        exact_only: bool = False,
    ) -> list[Mistake]:
        """The mistakes that explain a wrong equation's row.

        Each candidate edits one reference equation (mechanics.mistakes). Edits
        whose result *is* the student's equation (rescaled) win, from every target
        (one equation can be two mistakes: ``m*g*sin(beta) = m*R*theta''`` is the
        force equation without friction and the moment equation with I_C for I_P);
        otherwise two edits of one of the ``pair_targets`` (the first two targets by
        default) that together are the equation (:meth:`pairs`);
        otherwise the edits of the first target (the one most resembling the
        equation) under which the row lies in the edited reference's span — only
        that one: an edit elsewhere can change the solution so that it happens to
        satisfy the row, which explains nothing — and only those consistent with the
        student's ``correct`` equations (each still in the span of the reference so
        edited: a slip the student did not make in their other equations). The same
        kind about the same force is reported once. With ``exact_only``, only the edits
        whose result is the student's equation.
        """
        exact: list[tuple[Mistake, Row]] = []
        spanned: list[Mistake] = []
        refuted: set[int] = set()  # exact misreadings the student's other equations refute:
        # named after the readings they leave standing
        for i in targets:
            found = self._explaining(row, i)
            edited = {id(m): (e, also) for m, e, also in self.candidates(i)}
            exact += [(m, edited[id(m)][0]) for m in found[2].values()]
            refuted |= {
                id(m)
                for m in found[2].values()
                if m.also and not self.borne_out(m, i, *edited[id(m)], correct)
            }
            if found[1] and i == targets[0]:
                spanned = [m for m in found[1].values() if self.consistent(m, i, correct)]
        # of two exact readings, first one the student's other equations do not refute, then
        # one that is the student's equation times a number: "Dy's arm is L, not a" before
        # "the load acts at D", by which the student's Dy*L = P*L is the edited Dy*a = P*a
        # times L/a
        tester = self.prepared.tester
        exact.sort(
            key=lambda found: (id(found[0]) in refuted, not numeric_scale(tester, row, found[1]))
        )
        if exact_only:
            return once([m for m, _ in exact])
        pairs = targets[:PAIR_TARGETS] if pair_targets is None else list(pair_targets)
        return once([m for m, _ in exact]) or self.pairs(row, pairs) or once(spanned)

    def pairs(self, row: Row, targets: list[int]) -> list[Mistake]:
        """Two slips in one reference equation (of the first ``targets``) whose edits
        together *are* the wrong equation, rescaled — "the sign of friction and the
        parallel-axis term". Only exact matches count (with two edits, a match in the span
        would explain too much), searched within :data:`PAIR_SECONDS`; each found pair is
        one mistake, of the first slip's kind, whose ``together`` holds both."""
        found: list[Mistake] = []
        tester = self.prepared.tester
        try:
            with step_limit(PAIR_SECONDS):
                for i in targets:
                    reference = tester.reference[i]
                    single = [(m, r) for m, r, also in self.candidates(i) if not also]
                    for (a, ra), (b, rb) in itertools.combinations(single, 2):
                        if a.subject == b.subject and a.kind != b.kind:
                            continue  # two readings of one term: one of them is the slip
                        both = combined(ra, rb, reference)
                        if tester.explains(row, i, both) == 2:
                            residual = (
                                a.residual + b.residual - self.prepared.mech.reference[i].residual
                            )
                            found.append(replace(a, residual=residual, together=(a, b)))
                    if found:
                        return found[:MAX_PAIRS]
        except OutOfTime:
            pass
        return found[:MAX_PAIRS]

    def consistent(self, mistake: Mistake, i: int, correct: Sequence[Row]) -> bool:
        """Whether the student's correct equations all follow from the reference with this
        mistake of row ``i`` in it (so the student may have made it). A misreading of the
        whole motion (a moving support, a small angle: a mistake that edits several rows)
        may be made in one equation and not in another: it is always consistent."""
        if mistake.also:
            return True
        for m, edited, _ in self.candidates(i):
            if m is mistake:
                return all(self.prepared.tester.explains(c, i, edited) for c in correct)
        return True

    def borne_out(
        self, mistake: Mistake, i: int, edited: Row, also: dict[int, Row], correct: Sequence[Row]
    ) -> bool:
        """Whether a misreading of several rows leaves standing each of the student's correct
        equations that holds its subject (``skid``'s friction reversed in ΣM_C, where the
        student's right ΣF_x has it the right way: refuted). An equation without it says
        nothing about it, and neither does any equation about a reading of the motion (a
        moving support, a small angle: taken in one equation only, docs/feedback.md)."""
        model = self.prepared.mech.model
        force = next((f for f in model.forces if f.name == mistake.subject), None)
        if force is None:  # a body, a frame, a coordinate: a reading of the motion
            return True
        symbols = set().union(*(as_expr(c).free_symbols for c in force.vector))
        held = (symbols & set(model.unknowns)) or (symbols & set(model.given.values()))
        tester = self.prepared.tester
        return all(
            tester.explains(c, i, edited, also) for c in correct if held & c.expr.free_symbols
        )

    def _explaining(self, row: Row, i: int) -> dict[int, dict[tuple[str, ...], Mistake]]:
        """The candidates of row ``i`` that explain ``row``, by strength (2 exact, 1 in span)."""
        found: dict[int, dict[tuple[str, ...], Mistake]] = {1: {}, 2: {}}
        for mistake, edited, also in self.candidates(i):
            key = (mistake.kind, mistake.subject, mistake.point, mistake.detail)
            if key in found[2] or key in found[1]:
                continue
            strength = self.prepared.tester.explains(row, i, edited, also)
            if strength:
                found[strength][key] = mistake
        return found

    def answer_mistakes(self, row: Row, rows: Sequence[int] | None = None) -> Iterator[Mistake]:
        """The single mistakes of the reference ``rows`` (all its Newton–Euler equations by
        default) whose edited system gives this answer (an answer is solved from all the
        equations, so the slip can be in any of them), each edit once (:func:`edit_key`)."""
        seen: set[tuple] = set()
        reference = self.prepared.mech.reference
        for i in range(self.prepared.newton_euler) if rows is None else rows:
            for mistake, edited, also in self.candidates(i):
                key = edit_key(mistake, reference)
                if key not in seen and self.prepared.tester.explains(row, i, edited, also):
                    seen.add(key)
                    yield mistake

    def projected(self, residual: sympy.Expr, row: int) -> list[tuple[Mistake, Projection]]:
        """Mistakes along a direction of the student's own: ``residual`` (lhs − rhs as
        written) is a candidate mistake of a combination of the rows of ``row``'s body and
        kind (force or moment, about the same point) — e.g. the weight's magnitude where
        its component normal to an incline belongs; failing that, for a planar moment row,
        of the body's moments about another of the scene's points
        (:meth:`about_another_point`). Each
        mistake keeps ``row`` if the direction uses it, else the first row it uses (for its
        label); the projection says along what."""
        reference = self.prepared.mech.reference
        aim = reference[row]
        rows = {
            i: r.residual
            for i, r in enumerate(reference)
            if r.body == aim.body and r.kind.is_force == aim.kind.is_force and r.point == aim.point
        }
        found: list[tuple[Mistake, Projection]] = []
        with step_limit(PROJECTION_SECONDS):
            if len(rows) >= 2:
                for factors in directions(residual, rows, self.prepared):
                    share = row if factors.get(row, 0) else next(i for i in factors if factors[i])
                    found += self._of_projection(residual, factors, share)
                    if found:
                        return found
            if aim.kind is EquationKind.MOMENT:  # planar moments: about another point?
                found += self.about_another_point(residual, aim.body)
        return found

    def about_another_point(
        self, residual: sympy.Expr, body: str
    ) -> list[tuple[Mistake, Projection]]:
        """The mistakes of a moment equation about a point of the scene other than the one
        declared (``moments:``): ΣM_P = ΣM_Q + Δ × ΣF with Δ = r_Q − r_P, the body's moment row
        with its force rows, P found from their factors and named only if it is a declared
        point. A sign slip in ΣM_B is then no "pinB missing from ΣF_y, times L/2"."""
        reference = self.prepared.mech.reference
        kinds = {r.kind: i for i, r in enumerate(reference) if r.body == body}
        wanted = (EquationKind.MOMENT, EquationKind.FORCE_X, EquationKind.FORCE_Y)
        moment, fx, fy = (kinds.get(k) for k in wanted)
        origin = reference[moment].origin if moment is not None else None
        if moment is None or fx is None or fy is None or origin is None:
            return []
        rows = {i: reference[i].residual for i in (moment, fx, fy)}
        for factors in directions(residual, rows, self.prepared):
            k = factors[moment]
            if k == 0:
                continue
            at = (origin[0] - factors[fy] / k, origin[1] + factors[fx] / k)
            name = self._point_at(at)
            if name is None or name == reference[moment].point:
                continue
            found = self._about(residual, factors, k, moment, (name, at))
            if found:
                return found
        return []

    def _about(
        self,
        residual: sympy.Expr,
        factors: dict[int, sympy.Expr],
        k: sympy.Expr,
        moment: int,
        about: tuple[str, tuple[sympy.Expr, ...]],
    ) -> list[tuple[Mistake, Projection]]:
        """The candidate mistakes of ΣM_P itself (the factors over ``k``, the student's scale:
        a lever arm or a moment about another point is made at scale 1), each scaled back by
        ``k`` to be compared with the student's equation. Not every kind is a reading here
        (:data:`NOT_ABOUT_ANOTHER_POINT`)."""
        prepared = self.prepared
        mech = prepared.mech
        unit = {i: sympy.cancel(c / k) for i, c in factors.items()}
        equation = projected_equation(mech.reference, unit, about)
        extended = [*mech.reference, equation]
        scaled = projected_equation(mech.reference, factors, about)
        found = []
        for m in projected_candidates(mech, extended, prepared.is_identity):
            if m.also or m.kind in NOT_ABOUT_ANOTHER_POINT:
                continue
            m = replace(
                m,
                row=moment,
                residual=k * m.residual,
                correct=None if m.correct is None else k * m.correct,
                written=None if m.written is None else k * m.written,
            )
            if prepared.is_identity(residual - m.residual):
                found.append((m, Projection(factors, scaled)))
        return found

    def _point_at(self, position: tuple[sympy.Expr, ...]) -> str | None:
        """The declared point at ``position`` (on the motion), if there is one."""
        is_zero = self.prepared.is_identity
        for name, place in self.prepared.mech.model.points.items():
            if all(is_zero(a - b) for a, b in zip(position, place, strict=True)):
                return name
        return None

    def _of_projection(
        self, residual: sympy.Expr, factors: dict[int, sympy.Expr], share: int
    ) -> list[tuple[Mistake, Projection]]:
        """The candidate mistakes of the combination ``factors`` that *are* the student's
        equation, each labelled by row ``share``."""
        prepared = self.prepared
        mech = prepared.mech
        equation = projected_equation(mech.reference, factors)
        extended = [*mech.reference, equation]
        found = []
        for m in projected_candidates(mech, extended, prepared.is_identity):
            if m.also or not prepared.is_identity(residual - m.residual):
                continue
            found.append((replace(m, row=share), Projection(factors, equation)))
        return found
        return found
