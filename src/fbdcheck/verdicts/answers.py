"""The verdict on one answer: the quantity compared with the solved reference system.

An answer proven equal by the rank test is correct; otherwise the quantity is
solved from the reference (``expected``), a decimal answer is accepted within
the problem's tolerance, and a wrong one gets the single mistakes that would
give it (:class:`.search.MistakeSearch`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..deadline import DEFAULT_TIME_LIMIT, OutOfTime, limit
from ..mechanics.mistakes import Mistake
from ..mechanics.model import Parsed
from .references import PreparedReference
from .search import MistakeSearch

SIMPLIFY_SECONDS = 1.0  # for tidying an expected value


@dataclass
class AnswerVerdict:
    quantity: Parsed
    value: Parsed
    verdict: str  # "correct", "wrong", "undecided", "unparsed"
    expected: sympy.Expr | None = None
    reason: str = ""
    mistakes: list[Mistake] = field(default_factory=list)  # edits that give this answer


class AnswerJudge:
    """Judges answers against the solved reference, each under a time limit."""

    def __init__(
        self,
        prepared: PreparedReference,
        search: MistakeSearch,
        time_limit: float = DEFAULT_TIME_LIMIT,
    ):
        self.prepared = prepared
        self.search = search
        self.time_limit = time_limit

    def answer(self, quantity: Parsed, value: Parsed) -> AnswerVerdict:
        """The verdict on ``quantity = value`` (``undecided`` when its time runs out)."""
        if quantity.error or value.error:
            err = quantity.error or value.error
            return AnswerVerdict(quantity, value, "unparsed", reason=err.message)  # type: ignore[union-attr]
        try:
            with limit(self.time_limit):
                return self._answer(quantity, value)
        except OutOfTime as exc:
            return AnswerVerdict(quantity, value, "undecided", reason=str(exc))

    def _answer(self, quantity: Parsed, value: Parsed) -> AnswerVerdict:
        prepared = self.prepared
        found = prepared.membership(quantity.lhs - value.lhs)  # type: ignore[operator]
        if found.status in ("in_span", "zero"):  # proven equal: the answer is the expected value
            return AnswerVerdict(quantity, value, "correct", expected=value.lhs)
        expected = self.expected(quantity.lhs)
        result = AnswerVerdict(quantity, value, "wrong", expected=expected)
        if value.decimal and expected is not None and self._close(expected, value.lhs):
            result.verdict, result.reason = "correct", "within the tolerance"
        elif found.status != "not_in_span" or found.approximate:
            result.verdict, result.reason = "undecided", f"the rank test gave {found.status}"
        elif expected is None:  # nothing to compare with: not proven wrong
            result.verdict = "undecided"
            result.reason = f"the equations of the scene do not determine {quantity.text}"
        else:
            difference = quantity.lhs - value.lhs  # type: ignore[operator]
            row = prepared.tester.row(prepared.prepare(difference)[0])
            result.mistakes = self.search.answer_mistakes(row)
        return result

    def expected(self, quantity: sympy.Expr) -> sympy.Expr | None:
        """The quantity solved from the reference system, or None if it is not determined."""
        prepared = self.prepared
        try:
            solution = sympy.linsolve(prepared.reference, prepared.unknowns)
        except Exception:
            return None  # NotAlgebraic for sin(acos(1/3))) is no expected value, not a crash
        if not isinstance(solution, sympy.FiniteSet) or len(solution) != 1:
            return None
        values = dict(zip(prepared.unknowns, next(iter(solution)), strict=True))
        out = prepared.prepare(quantity)[0].xreplace(values)
        if out.free_symbols & set(prepared.unknowns):
            return None
        return tidy(out)

    def _close(self, expected: sympy.Expr, given: sympy.Expr) -> bool:
        """Whether a decimal answer is within the problem's relative tolerance."""
        model = self.prepared.mech.model
        a, b = expected.xreplace(model.given_values), given.xreplace(model.given_values)
        if a.free_symbols or b.free_symbols:
            return False
        a, b = sympy.N(a, 30), sympy.N(b, 30)
        scale = max(abs(a), abs(b))
        return bool(scale == 0 or abs(a - b) <= model.tolerance * scale)


def tidy(out: sympy.Expr) -> sympy.Expr:
    """``simplify``, else ``cancel``, each within a second; else the value as it is."""
    try:
        with limit(SIMPLIFY_SECONDS):
            return sympy.simplify(out)
    except OutOfTime:
        pass
    except Exception:
        return out
    try:
        with limit(SIMPLIFY_SECONDS):
            return sympy.cancel(out)
    except (OutOfTime, Exception):
        return out
