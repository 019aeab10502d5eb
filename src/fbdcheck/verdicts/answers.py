"""The verdict on one answer: the quantity compared with the solved reference system.

An answer proven equal by the rank test is correct; otherwise the quantity is
solved from the reference (``expected``, :mod:`.expected`), a decimal answer is
accepted within the problem's tolerance, one that holds on the trajectory from
the ``initial:`` state is correct with that label (:mod:`.trajectory`), and a
wrong one gets the single mistakes that would give it (:class:`.search.MistakeSearch`)
— only those in reference equations the student's correct equations do not account for.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import sympy

from ..deadline import DEFAULT_TIME_LIMIT, OutOfTime, step_limit
from ..mechanics.lagrange import lagrange_symbol, lagrange_values
from ..mechanics.model import Model, Parsed
from ..mechanics.oscillation import MATRIX, SINGLE, oscillation_symbol
from ..mechanics.symbols import coordinate_symbol
from .engine import Membership, Row
from .equations import EquationVerdict
from .expected import Expected, expected_value, tidy
from .oscillation import (
    expected_oscillation,
    inertia_slip,
    matrix_entry,
    numbered_as,
    precondition,
    relation,
    stiffness_and_damping,
)
from .references import PreparedReference
from .trajectory import (
    ON_TRAJECTORY,
    Integral,
    known_integrals,
    on_trajectory,
    scene_integrals,
)
from .work import working_forces

if TYPE_CHECKING:
    from ..mechanics.mistakes import Mistake
    from .search import MistakeSearch

MISTAKE_SECONDS = 2.0  # for the mistakes that explain a wrong answer


@dataclass
class AnswerVerdict:
    quantity: Parsed
    value: Parsed
    verdict: str  # "correct", "wrong", "undecided", "unparsed"
    expected: sympy.Expr | None = None
    reason: str = ""
    mistakes: list[Mistake] = field(default_factory=list)  # edits that give this answer
    on_trajectory: bool = False  # correct on the motion from initial:, not for every state


class AnswerJudge:
    """Judges answers against the solved reference, each under a time limit. ``search``
    gives the mistake search when a wrong answer needs it (the judge makes it then)."""

    def __init__(
        self,
        prepared: PreparedReference,
        search: Callable[[], MistakeSearch],
        time_limit: float = DEFAULT_TIME_LIMIT,
    ):
        self.prepared = prepared
        self.search = search
        self.time_limit = time_limit
        self._solved: dict[sympy.Expr, Expected] = {}  # each quantity solved once

    def answer(
        self, quantity: Parsed, value: Parsed, verdicts: list[EquationVerdict] | None = None
    ) -> AnswerVerdict:
        """The verdict on ``quantity = value`` (``undecided`` when its time runs out). The
        student's equation ``verdicts``, if given, supply their first integrals and limit
        the mistakes to the reference equations their correct ones do not account for."""
        if quantity.error or value.error:
            err = quantity.error or value.error
            return AnswerVerdict(quantity, value, "unparsed", reason=err.message)  # type: ignore[union-attr]
        try:
            with step_limit(self.time_limit):
                return self._answer(quantity, value, verdicts or [])
        except OutOfTime as exc:
            return AnswerVerdict(quantity, value, "undecided", reason=str(exc))

    def _answer(
        self, quantity: Parsed, value: Parsed, verdicts: list[EquationVerdict]
    ) -> AnswerVerdict:
        model = self.prepared.mech.model
        if self.prepared.contradictory:
            return AnswerVerdict(quantity, value, "undecided", reason=self.prepared.CONTRADICTORY)
        if model.linearize is not None and quantity.lhs == oscillation_symbol(quantity.name):
            return self._oscillation(quantity, value)
        if quantity.lhs == lagrange_symbol(quantity.name):
            return self._lagrange(quantity, value)
        difference = quantity.lhs - value.lhs  # type: ignore[operator]
        found = self.prepared.membership(difference)
        if found.status in ("in_span", "zero"):  # proven equal: the answer is the expected value
            return AnswerVerdict(quantity, value, "correct", expected=value.lhs)
        if self.prepared.mech.model.given_values:  # 9.81 for g, as the equations allow
            again = self.prepared.membership(difference, values=True)
            if again.status in ("in_span", "zero") and not again.approximate:
                reason = "correct for the given values"
                return AnswerVerdict(quantity, value, "correct", expected=value.lhs, reason=reason)
        # On the trajectory from initial: first, as an answer right there needs no expected
        # value; a decimal answer is tried there only after its tolerance (in _wrong).
        tried = None
        exact = found.status == "not_in_span" and not found.approximate
        if model.initial and not value.decimal and exact:
            tried = AnswerVerdict(quantity, value, "wrong")
            self._trajectory(tried, difference, verdicts)
            if tried.verdict == "correct":
                return tried
        solved = self.solve(quantity.lhs)
        result = AnswerVerdict(quantity, value, "wrong", expected=solved.value)
        if value.decimal and solved.value is None:  # a tolerance needs the value
            result.verdict = "undecided"
            result.reason = f"its decimals cannot be compared: {solved.reason}"
        elif value.decimal and self._close(solved.value, value.lhs):
            result.verdict, result.reason = "correct", "within the tolerance"
        elif found.status != "not_in_span" or found.approximate:
            result.verdict, result.reason = "undecided", undecidable_answer(found)
        elif not solved.determined or (solved.value == quantity.lhs and not model.initial):
            # nothing to compare with: not proven wrong (a state, x' say, solves to itself)
            result.verdict, result.expected = "undecided", None
            result.reason = f"the equations of the scene do not determine {quantity.text}"
        else:
            self._wrong(result, difference, solved, verdicts, tried)
        return result

    def _wrong(
        self,
        result: AnswerVerdict,
        difference: sympy.Expr,
        solved: Expected,
        verdicts: list[EquationVerdict],
        tried: AnswerVerdict | None = None,
    ) -> None:
        """Not the reference for every state: on the trajectory from ``initial:``, perhaps
        (``tried`` there already, unless it is a decimal answer); else wrong, with the
        mistakes (in equations the student got wrong) that give it."""
        if self.prepared.mech.model.initial:
            if tried is None:
                self._trajectory(result, difference, verdicts)
            else:  # tried before solving, and not correct there: its outcome stands
                result.verdict, result.reason = tried.verdict, tried.reason
            if result.verdict != "wrong":
                return
        if solved.value is None:
            result.reason = _joined(result.reason, f"no expected value: {solved.reason}")
        prepared = self.prepared
        row = prepared.tester.row(prepared.prepare(difference)[0])
        result.mistakes = self.theirs(self.mistakes(row, solved.support), verdicts)

    def _trajectory(
        self, result: AnswerVerdict, difference: sympy.Expr, verdicts: list[EquationVerdict]
    ) -> None:
        """Correct if it holds where the first integrals keep their initial values."""
        integrals = self.integrals(verdicts)
        if not integrals:
            working = working_forces(self.prepared)
            why = (
                f"the energy is not conserved: {', '.join(working)} "
                f"{'does' if len(working) == 1 else 'do'} work"
                if working
                else "no first integral is known"
            )
            result.reason = (
                "it does not hold for every state, and the trajectory from the initial state "
                f"is not followed ({why})"
            )
            return
        found, reason = on_trajectory(self.prepared, integrals, difference), ON_TRAJECTORY
        if found.status in ("fails", "undecided") and self.prepared.mech.model.given_values:
            numbers = on_trajectory(self.prepared, integrals, difference, values=True)
            if numbers.status == "holds":  # written with the given values' numbers
                found, reason = numbers, f"{ON_TRAJECTORY}, for the given values"
        if found.status == "unused":
            return
        if found.status == "holds":
            result.verdict, result.reason, result.on_trajectory = "correct", reason, True
            result.expected = result.value.lhs
        elif found.status == "undecided":
            result.verdict = "undecided"
            result.reason = (
                "it does not hold for every state; whether it holds on the trajectory from "
                f"the initial state could not be decided ({found.reason})"
            )
        elif found.exact:
            result.reason = (
                "it holds neither for every state nor on the trajectory from the initial state"
            )
        else:
            result.reason = (
                "it does not hold for every state; on the trajectory from the initial state it "
                "is not decided (the first integrals leave more than one dimension of states)"
            )

    def integrals(self, verdicts: list[EquationVerdict]) -> list[Integral]:
        """The first integrals known here: the scene's energy (made once), the student's."""
        return scene_integrals(self.prepared) + known_integrals(
            self.prepared, verdicts, scene=False
        )

    def mistakes(self, row: Row, support: list[int] | None) -> list[Mistake]:
        """The single mistakes whose edited system gives this answer. Only an edit of a row
        that determines the quantity (``support``, :func:`.expected.support`) can change
        it — the other rows' edits leave those rows, and so the quantity, as they are — so
        only those rows' candidates are tried, within :data:`MISTAKE_SECONDS` (what is found
        by then is the diagnosis)."""
        rows = [i for i in range(self.prepared.newton_euler) if support is None or i in support]
        found: list[Mistake] = []
        deadline = None  # unbound if an outer deadline passes as the step's is set
        try:
            with step_limit(MISTAKE_SECONDS, "searching the mistakes") as deadline:
                for mistake in self.search().answer_mistakes(row, rows):
                    found.append(mistake)  # kept as found: the deadline may stop the search
        except OutOfTime as exc:
            if deadline is None or exc.deadline is not deadline:
                raise
        return found

    def theirs(self, mistakes: list[Mistake], verdicts: list[EquationVerdict]) -> list[Mistake]:
        """The mistakes in reference equations that the student's correct equations (with
        the constraints) do not account for; all of them if the student wrote none."""
        rows = [v.row for v in verdicts if v.correct and v.row is not None]
        if not verdicts or not rows or not mistakes:
            return mistakes
        tester = self.prepared.tester
        covered = tester.covered([*rows, *tester.reference[self.prepared.newton_euler :]])
        from .search import edited_rows  # loaded with the search that found the mistakes

        reference = self.prepared.mech.reference
        return [m for m in mistakes if not any(covered[i] for i in edited_rows(m, reference))]

    def _oscillation(self, quantity: Parsed, value: Parsed) -> AnswerVerdict:
        """ω_n, the period, ζ or a natural frequency, by its relation to the linearized
        equations solved for the accelerations (verdicts.oscillation)."""
        mech, name = self.prepared.mech, quantity.name
        assert mech.model.linearize is not None and value.lhs is not None
        if MATRIX.fullmatch(name):
            entry = matrix_entry(mech.model, mech.reduction, name)
            if isinstance(entry, str):
                return AnswerVerdict(quantity, value, "undecided", reason=entry)
            difference = self.prepared.prepare(value.lhs - entry, instant=False)[0]
            if self.prepared.tester_for(instant=False).is_zero(difference):
                return AnswerVerdict(quantity, value, "correct", expected=value.lhs)
            return AnswerVerdict(quantity, value, "wrong", expected=entry)
        found = stiffness_and_damping(
            self.expected, mech.reduction.free_positions, mech.model.linearize
        )
        if isinstance(found, str):
            return AnswerVerdict(quantity, value, "undecided", reason=found)
        reason = precondition(name, *found)
        if reason:
            return AnswerVerdict(quantity, value, "undecided", reason=reason)
        given = mech.model.given_values
        if value.lhs.is_nonpositive or value.lhs.xreplace(given).is_nonpositive:
            return AnswerVerdict(quantity, value, "wrong", reason=f"{name} is positive")
        expected = expected_oscillation(name, *found, given)
        holds = self._vanishes(relation(name, value.lhs, *found), value, expected)
        if holds is None and value.decimal and expected is None and name not in SINGLE:
            holds = numbered_within(mech.model, name, value.lhs, found[0])
        if holds is None:
            why = ""
            if name in ("omega_n", "period"):
                stiffness, is_zero = found[0][0][0], self.prepared.tester.is_zero
                why = inertia_slip(mech.model, mech.reduction, value.lhs, stiffness, name, is_zero)
            return AnswerVerdict(quantity, value, "wrong", expected=expected, reason=why)
        misplaced = (
            self._vanishes(value.lhs**2 - expected**2, value, expected) is None
            if expected is not None
            else name not in SINGLE
            and not numbered_as(name, value.lhs, found[0], given, tolerance_for(mech.model, value))
        )
        if misplaced:
            reason = "a natural frequency, but not this one: they are numbered from the lowest"
            return AnswerVerdict(quantity, value, "wrong", expected=expected, reason=reason)
        return AnswerVerdict(quantity, value, "correct", expected=value.lhs, reason=holds)

    def _vanishes(self, expr: sympy.Expr, value: Parsed, expected: sympy.Expr | None) -> str | None:
        """Whether an oscillation's relation ``expr`` holds: ``""`` exactly; else as the
        problem's numbers allow it, with the reason — at the given values, or, for a decimal
        answer, ``expected`` within the tolerance; None if it does not."""
        is_zero, given = self.prepared.tester.is_zero, self.prepared.mech.model.given_values
        if is_zero(expr):
            return ""
        if given and is_zero(expr.xreplace(given)):
            return "correct for the given values"
        if value.decimal and expected is not None and self._close(expected, value.lhs):
            return "within the tolerance"
        return None

    def _lagrange(self, quantity: Parsed, value: Parsed) -> AnswerVerdict:
        """T, V (up to a constant: its gradient in the free coordinates) or a generalized
        force, against the model's (mechanics.lagrange)."""
        mech, name, prepared = self.prepared.mech, quantity.name, self.prepared
        free = mech.reduction.free_positions
        if name.startswith("Q_") and name[2:] not in free:
            reason = f"{name[2:]} is not a free coordinate (the constraints fix it)"
            return AnswerVerdict(quantity, value, "undecided", reason=reason)
        rights = lagrange_values(mech.model, mech.reduction, name)
        if not rights:
            return AnswerVerdict(quantity, value, "undecided", reason="V cannot be written here")
        given = prepared.prepare(value.lhs, instant=False)[0]
        for right in rights:
            difference = prepared.prepare(value.lhs - right, instant=False)[0]
            parts = [difference]
            if name == "V":  # up to a constant
                parts = [sympy.diff(difference, coordinate_symbol(q)) for q in free]
                parts += [sympy.diff(given, coordinate_symbol(q, 1)) for q in free]
            if all(prepared.tester_for(instant=False).is_zero(p) for p in parts):
                return AnswerVerdict(quantity, value, "correct", expected=value.lhs)
        return AnswerVerdict(quantity, value, "wrong", expected=tidy(rights[0]))

    def solve(self, quantity: sympy.Expr) -> Expected:
        """The quantity solved from the reference, exactly (:func:`.expected.expected_value`);
        an unknown point of application as P/N (verdicts.locations)."""
        prepared = self.prepared
        if quantity in prepared.locations:
            p, n = (self.solve(s) for s in prepared.locations[quantity])
            if p.value is None or n.value is None or n.value == 0:
                return Expected(None, p.reason or n.reason, p.determined and n.determined)
            return Expected(sympy.cancel(p.value / n.value), determined=True)
        if quantity not in self._solved:  # an oscillation's answers share their solutions
            tester = prepared.tester_for(mode="exact")
            self._solved[quantity] = expected_value(
                tester, tester.row(prepared.prepare(quantity)[0])
            )
        return self._solved[quantity]

    def expected(self, quantity: sympy.Expr) -> sympy.Expr | None:
        """The quantity solved from the reference, or None if it is not determined."""
        return self.solve(quantity).value

    def _close(self, expected: sympy.Expr, given: sympy.Expr) -> bool:
        """Whether a decimal answer is within the problem's relative tolerance at the given
        values (a number then: with a symbol left, decimals are exact as written)."""
        model = self.prepared.mech.model
        a, b = expected.xreplace(model.given_values), given.xreplace(model.given_values)
        if a.free_symbols or b.free_symbols:
            return False
        a, b = sympy.N(a, 30), sympy.N(b, 30)
        scale = max(abs(a), abs(b))
        return bool(scale == 0 or abs(a - b) <= model.tolerance * scale)


def tolerance_for(model: Model, value: Parsed) -> float:
    """How near a float comparison must come: the problem's tolerance for a decimal answer,
    else only rounding's."""
    return float(model.tolerance) if value.decimal else 1e-9


def numbered_within(model: Model, name: str, value: sympy.Expr, a: list) -> str | None:
    """A decimal frequency of three or more degrees of freedom (no formula to compare it
    with): the ``name``-th at the given values within the tolerance, when those make every
    quantity a number."""
    symbols = sympy.Matrix(a).free_symbols | value.free_symbols
    if symbols - model.given_values.keys():
        return None  # a symbol left: the decimals are exact as written
    within = numbered_as(name, value, a, model.given_values, float(model.tolerance))
    return "within the tolerance" if within else None


def _joined(first: str, second: str) -> str:
    return f"{first}; {second}" if first else second


def undecidable_answer(found: Membership) -> str:
    """Why the exact test could not tell an answer right or wrong, in words."""
    if found.approximate:
        return (
            "it involves abs(), inverse trigonometric functions or roots that the exact "
            "test cannot decide"
        )
    return {
        "nonlinear": "it is not linear in the unknowns, as the test needs",
        "undefined": "it cannot be evaluated at any sample point",
        "disagree": "the two sample points disagree (a special state?)",
    }.get(found.status, f"the exact test could not decide it ({found.status})")
