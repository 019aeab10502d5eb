"""The judge of one scene: a façade over the verdict parts, one job each.

- :mod:`.references` — the reference equations prepared for the rank tests of a mode;
- :mod:`.equations` — the verdict on each student equation;
- :mod:`.answers` — the verdict on each answer;
- :mod:`.search` — the mistakes that explain a wrong equation or answer;
- :mod:`.sufficiency` — which unknowns the correct equations leave free;
- :mod:`.work` — which forces do work on the motion;
- :mod:`.memo` — what later stages keep per scene.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import sympy

from ..deadline import DEFAULT_TIME_LIMIT, OutOfTime, step_limit
from ..mechanics import Mechanics
from ..mechanics.model import Parsed
from .answers import AnswerJudge, AnswerVerdict
from .engine import Backend, Membership, RankTester, Row
from .equations import CORRECT, VERDICTS, EquationJudge, EquationVerdict
from .memo import StageMemo
from .modes import DEFAULT_MODE
from .references import PreparedReference
from .sufficiency import Sufficiency
from .work import working_forces

if TYPE_CHECKING:  # the mistake search is loaded when something is wrong
    from ..mechanics.mistakes import Mistake
    from .projection import Projection
    from .search import Candidate, MistakeSearch

__all__ = [  # the verdicts the façade returns, with the façade
    "CORRECT",
    "DEFAULT_TIME_LIMIT",
    "VERDICTS",
    "AnswerVerdict",
    "EquationVerdict",
    "Judge",
]


class Judge:
    """Judges equations and answers against the reference of one scene.

    Built from :class:`PreparedReference` (``prepared``) and the parts that use
    it: ``equations``, ``answers``, ``search`` and ``sufficiency``. Setting
    ``time_limit`` sets it for every part. The mistake search (and the catalogue of
    mistakes it loads) is made when a wrong equation or answer first asks for it.
    """

    def __init__(
        self,
        mech: Mechanics,
        seed: str = "0",
        time_limit: float = DEFAULT_TIME_LIMIT,
        mode: str = DEFAULT_MODE,
    ):
        self.prepared = PreparedReference(mech, seed, mode)
        self.equations = EquationJudge(self.prepared, time_limit)
        self._search: MistakeSearch | None = None
        self.answers = AnswerJudge(self.prepared, self.mistake_search, time_limit)
        self.sufficiency = Sufficiency(self.prepared, time_limit)
        self.memo = StageMemo()  # for later stages (feedback's tidied reference text)
        self._time_limit = time_limit

    def mistake_search(self) -> MistakeSearch:
        """The mistakes that explain a wrong equation or answer, made on first use (a
        method, not a closure: a judge is pickled to the workers that grade)."""
        if self._search is None:
            from .search import MistakeSearch

            self._search = MistakeSearch(self.prepared)
        return self._search

    @property
    def search(self) -> MistakeSearch:
        return self.mistake_search()

    @property
    def time_limit(self) -> float:
        """Seconds per equation, answer or sufficiency test."""
        return self._time_limit

    @time_limit.setter
    def time_limit(self, seconds: float) -> None:
        self._time_limit = seconds
        for part in (self.equations, self.answers, self.sufficiency):
            part.time_limit = seconds

    # The prepared reference.

    @property
    def mech(self) -> Mechanics:
        return self.prepared.mech

    @property
    def mode(self) -> str:
        return self.prepared.mode

    @property
    def seed(self) -> str:
        return self.prepared.seed

    @property
    def unknowns(self) -> list[sympy.Symbol]:
        return self.prepared.unknowns

    @property
    def instant(self) -> dict[sympy.Symbol, sympy.Expr]:
        return self.prepared.instant

    @property
    def tester(self) -> RankTester:
        return self.prepared.tester

    @property
    def reference(self) -> list[sympy.Expr]:
        return self.prepared.reference

    @property
    def labels(self) -> list[str]:
        return self.prepared.labels

    @property
    def accelerations(self) -> list[sympy.Symbol]:
        return self.prepared.accelerations

    def prepare(
        self, expr: sympy.Expr, values: bool = False, instant: bool = True
    ) -> tuple[sympy.Expr, list[str]]:
        return self.prepared.prepare(expr, values, instant)

    def tester_for(
        self, values: bool = False, instant: bool = True, mode: str | None = None
    ) -> RankTester:
        return self.prepared.tester_for(values, instant, mode)

    def membership(
        self,
        residual: sympy.Expr,
        values: bool = False,
        instant: bool = True,
        mode: str | None = None,
    ) -> Membership:
        return self.prepared.membership(residual, values, instant, mode)

    def backend(self, mode: str) -> Backend:
        return self.prepared.backend(mode)

    def is_kinematic(self, expr: sympy.Expr) -> bool:
        return self.prepared.is_kinematic(expr)

    def is_identity(self, expr: sympy.Expr) -> bool:
        return self.prepared.is_identity(expr)

    # Verdicts, the mistake search, sufficiency and work.

    def equation(self, index: int, parsed: Parsed) -> EquationVerdict:
        return self.equations.equation(index, parsed)

    def with_their_integrals(self, verdicts: list[EquationVerdict]) -> None:
        """Wrong equations right on the trajectory by the student's own first integrals
        (:func:`.trajectory.with_their_integrals`), within the time limit."""
        if not self.mech.model.initial or not any(v.first_integral for v in verdicts):
            return
        from .trajectory import with_their_integrals  # with initial: and their integrals only

        try:
            with step_limit(self.time_limit):
                with_their_integrals(self.prepared, verdicts)
        except OutOfTime:
            pass

    def answer(
        self, quantity: Parsed, value: Parsed, verdicts: list[EquationVerdict] | None = None
    ) -> AnswerVerdict:
        return self.answers.answer(quantity, value, verdicts)

    def expected(self, quantity: sympy.Expr) -> sympy.Expr | None:
        return self.answers.expected(quantity)

    def explanations(
        self,
        row: Row,
        targets: list[int],
        correct: Sequence[Row] = (),
        pair_targets: Sequence[int] | None = None,
        exact_only: bool = False,
    ) -> list[Mistake]:
        return self.search.explanations(row, targets, correct, pair_targets, exact_only)

    def projected(self, residual: sympy.Expr, row: int) -> list[tuple[Mistake, Projection]]:
        return self.search.projected(residual, row)

    def candidates(self, i: int) -> list[Candidate]:
        return self.search.candidates(i)

    def undetermined(self, verdicts: list[EquationVerdict]) -> list[sympy.Symbol]:
        return self.sufficiency.undetermined(verdicts)

    def reference_undetermined(self, instant: bool = True) -> list[sympy.Symbol]:
        return self.sufficiency.reference_undetermined(instant)

    def reference_rank(self) -> int:
        return self.sufficiency.reference_rank()

    @property
    def contradictory(self) -> bool:
        """The scene's own equations contradict each other: nothing can be judged."""
        return self.prepared.contradictory

    def implied_zero(self, unknown: sympy.Symbol) -> bool:
        """Whether the reference makes ``unknown`` zero (a zero-force member's force)."""
        tester = self.prepared.tester
        with step_limit(self.time_limit):
            return tester.membership(tester.row(unknown)).status == "in_span"

    def left_out(self, verdicts: list[EquationVerdict]) -> list[int]:
        return self.sufficiency.left_out(verdicts)

    def told_on_the_motion(self, verdicts: list[EquationVerdict]) -> bool:
        return self.sufficiency.told_on_the_motion(verdicts)

    def covered(self, verdicts: list[EquationVerdict]) -> list[bool]:
        """Per reference row (then each constraint), whether the correct ``verdicts``
        account for it (:meth:`Sufficiency.covered`)."""
        return self.sufficiency.covered(verdicts)

    def credited(
        self, verdicts: list[EquationVerdict], last: set[int], first: frozenset[int] = frozenset()
    ) -> list[bool]:
        """Per reference row, whether the correct ``verdicts`` earn it by rank, rows in
        ``first`` taken first and in ``last`` last (:meth:`Sufficiency.credited`)."""
        return self.sufficiency.credited(verdicts, last, first)

    def working_forces(self) -> list[str]:
        return working_forces(self.prepared)
