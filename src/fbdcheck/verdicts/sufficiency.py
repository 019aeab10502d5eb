"""Sufficiency: which unknowns the student's correct equations still leave free.

The correct equations' rows, with the constraints that stay implicit, must
determine every unknown (rank = number of unknowns, docs/design.md §4); the same test
of the reference itself says whether the problem does.
"""

from __future__ import annotations

import sympy

from ..deadline import DEFAULT_TIME_LIMIT, step_limit
from .credit import credited
from .engine import RankTester, Row
from .equations import EquationVerdict
from .references import PreparedReference


class Sufficiency:
    """Rank tests of what a set of equations determines, under a time limit."""

    def __init__(self, prepared: PreparedReference, time_limit: float = DEFAULT_TIME_LIMIT):
        self.prepared = prepared
        self.time_limit = time_limit

    def undetermined(self, verdicts: list[EquationVerdict]) -> list[sympy.Symbol]:
        """Unknowns that the correct equations (with the constraints) leave undetermined."""
        tester = self.prepared.tester
        rows = [v.row for v in verdicts if v.correct and v.row is not None]
        rows += tester.reference[self.prepared.newton_euler :]
        with step_limit(self.time_limit):
            free = tester.undetermined(rows)
            if free and any(v.on_trajectory for v in verdicts):
                free = self._on_the_motion(verdicts, rows, free)
            return [self._named(j) for j in free]

    def _on_the_motion(
        self, verdicts: list[EquationVerdict], rows: list[Row], free: list[int]
    ) -> list[int]:
        """What is left free with the equations right on the trajectory only counted there:
        a released rod's radial equation with θ'² from the energy, beside its other two,
        determines the pin's reaction on the motion (at the points of the level set)."""
        from .trajectory import undetermined_on_the_motion  # with initial: only

        there = undetermined_on_the_motion(self.prepared, verdicts, rows)
        return free if there is None else [j for j in free if j in there]

    def told_on_the_motion(self, verdicts: list[EquationVerdict]) -> bool:
        """Whether what the equations right on the trajectory only determine there could be
        told (else they count for nothing, and the report says why)."""
        from .trajectory import undetermined_on_the_motion  # with initial: only

        tester = self.prepared.tester
        rows = [v.row for v in verdicts if v.correct and v.row is not None]
        rows += tester.reference[self.prepared.newton_euler :]
        with step_limit(self.time_limit):
            return undetermined_on_the_motion(self.prepared, verdicts, rows) is not None

    def reference_undetermined(self, instant: bool = True) -> list[sympy.Symbol]:
        """Unknowns the reference itself leaves free (at the instant, or in general)."""
        tester = self.prepared.tester_for(instant=instant)
        with step_limit(self.time_limit):
            return [self._named(j) for j in tester.undetermined(tester.reference)]

    def _named(self, j: int) -> sympy.Symbol:
        """The unknown of column j as the student named it (x for P = N·x)."""
        u = self.prepared.unknowns[j]
        return next((x for x, (p, _) in self.prepared.locations.items() if p == u), u)

    def left_out(self, verdicts: list[EquationVerdict]) -> list[int]:
        """The Newton–Euler reference rows the correct equations (with the constraints) do not
        account for: what is missing when the reference itself leaves unknowns free."""
        with step_limit(self.time_limit):
            covered = self.covered(verdicts)
        return [i for i, ok in enumerate(covered[: self.prepared.newton_euler]) if not ok]

    def covered(self, verdicts: list[EquationVerdict]) -> list[bool]:
        """Per reference row, whether the correct equations (with the constraints) account
        for it: for every state (for the given values, where one of them is right only for
        those), or on the motion with those right on the trajectory only."""
        tester = self.prepared.tester
        rows = [v.row for v in verdicts if v.correct and v.row is not None]
        rows += tester.reference[self.prepared.newton_euler :]
        counted, there_rows = self._counted(verdicts)
        covered = counted.covered(there_rows)
        if not all(covered) and any(v.on_trajectory and v.correct for v in verdicts):
            from .trajectory import covered_on_the_motion  # with initial: only

            there = covered_on_the_motion(self.prepared, verdicts, rows)
            if there is not None:
                covered = [a or b for a, b in zip(covered, there, strict=True)]
        return covered

    def reference_rank(self) -> int:
        """How many independent equations the reference has (with the constraints)."""
        with step_limit(self.time_limit):
            return self.prepared.tester.reference_rank()

    def credited(
        self, verdicts: list[EquationVerdict], last: set[int], first: frozenset[int] = frozenset()
    ) -> list[bool]:
        """Per Newton–Euler reference row, whether the correct equations earn it
        (:meth:`RankTester.credited`): those :meth:`covered` and, for each direction of
        theirs beyond, one row more — on turned axes, ΣF along a slope for ΣF_x or ΣF_y.
        The rows in ``first`` are taken first, those in ``last`` (a wrong equation was aimed
        at each) last. Where an
        equation is right only for the given values, every row is counted with them put in
        (without them its row is outside the span: three forms of one equation would be three
        directions)."""
        n = self.prepared.newton_euler
        with step_limit(self.time_limit):
            covered = self.covered(verdicts)
            order = [i for i in range(n) if i in first and i not in last]
            order += [i for i in range(n) if i not in first and i not in last]
            order += [i for i in range(n) if i in last]
            tester, rows = self._counted(verdicts)
            return credited(tester, rows, covered, order)[:n]

    def _counted(self, verdicts: list[EquationVerdict]) -> tuple[RankTester, list[Row]]:
        """The rank test the correct equations are counted in, and their rows with the
        constraints: the given values put in where one of them is right only for those."""
        prepared = self.prepared
        rows = [v.row for v in verdicts if v.correct and v.row is not None]
        tester = prepared.tester
        if any(v.correct and v.with_values for v in verdicts):
            tester = prepared.tester_for(values=True)
            values = prepared.mech.model.given_values
            rows = [tester.row(r.expr.xreplace(values)) for r in rows]
        return tester, rows + tester.reference[prepared.newton_euler :]
