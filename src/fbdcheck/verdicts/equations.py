"""The verdict on one student equation: matches, combination, wrong, vacuous, undecided.

The equation is prepared like the reference (:mod:`.references`) and its row
tested for membership in the reference span. What is not in the span may
still be right in a weaker sense — a kinematic relation whose rate follows
from the constraints, an energy equation whose rate is a combination (a first
integral), an equation right for the given values — or be undecidable by the
exact test; each case says so in its reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import sympy

from ..deadline import DEFAULT_TIME_LIMIT, OutOfTime, step_limit
from ..field import Resample
from ..mechanics.model import Parsed
from .engine import SLOTS, Membership, Row
from .floating import off_the_solution
from .references import PreparedReference

VERDICTS = ("matches", "combination", "wrong", "vacuous", "undecided", "unparsed")
CORRECT = ("matches", "combination")

UNDECIDABLE = {  # Membership.status -> why the rank test gives no verdict
    "nonlinear": "it is not linear in the unknowns ({unknowns}), so the rank test does not apply",
    "undefined": "it is undefined (division by zero) at every sample point",
    "disagree": "the two independent sample points disagree",
}


@dataclass
class EquationVerdict:
    index: int  # 1-based, in file order
    parsed: Parsed
    verdict: str
    proportional_to: int | None = None  # the index of the reference equation it is a multiple of
    involved: list[int] = field(default_factory=list)  # reference rows of a combination
    reason: str = ""
    assumptions: list[str] = field(default_factory=list)
    kinematic: bool = False
    row: Row | None = None
    first_integral: bool = False  # an energy or momentum equation, checked through its rate
    rounding: str = ""  # "1/3 for 0.3333333333, to 1e-10": right if the decimals were exact
    proved: bool = False  # proof mode: a symbolic certificate of the rank test's finding made
    on_trajectory: bool = False  # right on the motion from initial:, not for every state (its
    # row, outside the span, then stands for nothing: row is None)
    with_values: bool = False  # right only for the given values: its row, prepared without
    # them, lies outside the span at the sample points

    @property
    def correct(self) -> bool:
        return self.verdict in CORRECT


class EquationJudge:
    """Judges student equations against a prepared reference, each under a time limit."""

    def __init__(self, prepared: PreparedReference, time_limit: float = DEFAULT_TIME_LIMIT):
        self.prepared = prepared
        self.time_limit = time_limit

    def equation(self, index: int, parsed: Parsed) -> EquationVerdict:
        """The verdict on equation ``index`` (``undecided`` when its time runs out)."""
        if parsed.error is not None:
            return EquationVerdict(index, parsed, "unparsed", reason=parsed.error.message)
        try:
            with step_limit(self.time_limit):
                return self._equation(index, parsed)
        except OutOfTime as exc:
            return EquationVerdict(index, parsed, "undecided", reason=str(exc))

    def _equation(self, index: int, parsed: Parsed) -> EquationVerdict:
        prepared, tester = self.prepared, self.prepared.tester
        residual = parsed.lhs - parsed.rhs  # type: ignore[operator]
        kinematic = prepared.is_kinematic(residual)
        residual = prepared.in_coordinates(residual)  # differentiated below, as it is
        expr, assumptions = prepared.prepare(residual)
        row = tester.row(expr)
        found = tester.membership(row)
        verdict = EquationVerdict(
            index, parsed, "wrong", assumptions=assumptions, kinematic=kinematic, row=row
        )
        if prepared.contradictory and found.status != "zero" and not self._own(found):
            # every equation is in the span of a contradiction: only one of the diagram's
            # own equations, rescaled, still says something
            verdict.verdict, verdict.reason = "undecided", prepared.CONTRADICTORY
            return verdict
        if found.status in ("zero", "in_span"):
            if not self._proved(row, found):
                verdict.verdict = "undecided"
                verdict.reason = (
                    "the exact test finds it correct, but sympy could not prove it symbolically"
                )
                return verdict
            verdict.proved = prepared.mode == "proof"
        if found.status == "zero":
            if tester.is_zero(residual):
                verdict.verdict, verdict.reason = "vacuous", "it reduces to 0 = 0"
            elif prepared.instant and self._zero_only_there(parsed, residual):
                verdict.verdict = "vacuous"
                verdict.reason = "at the given instant it reduces to 0 = 0"
            else:
                verdict.verdict, verdict.kinematic = "matches", True
            return verdict
        if found.status == "in_span":
            correct(verdict, found)
            if prepared.instant:
                general = prepared.membership(residual, instant=False)
                if general.status != "in_span":
                    verdict.reason = "it holds at the given instant, not in general"
            return verdict
        if found.status == "not_in_span":
            return self._not_in_span(verdict, residual, found)
        verdict.verdict = "undecided"
        unknowns = ", ".join(map(str, prepared.unknowns))
        verdict.reason = UNDECIDABLE[found.status].format(unknowns=unknowns)
        return verdict

    def _zero_only_there(self, parsed: Parsed, residual: sympy.Expr) -> bool:
        """Whether an equation is 0 = 0 at the given instant only: each side 0 there and
        the relation not true for every state (an energy equation at rest, θ = 0). Not
        ``x' = R*w0`` (it says what x' is there) nor ``x' = R*theta'`` (true always)."""
        prepared = self.prepared
        sides = (parsed.lhs, parsed.rhs)
        if not all(prepared.tester.is_zero(prepared.prepare(side)[0]) for side in sides):
            return False
        return prepared.membership(residual, instant=False).status != "zero"

    def _own(self, found: Membership) -> bool:
        """Whether the equation is one of the reference's, rescaled, and one that holds an
        unknown (two equations of constants alone are always proportional)."""
        i = found.proportional_to
        if i is None:
            return False
        return bool(self.prepared.reference[i].free_symbols & set(self.prepared.unknowns))

    def _proved(self, row: Row, found: Membership) -> bool:
        """In ``proof`` mode, whether sympy certifies the rank test's finding."""
        if self.prepared.mode != "proof":
            return True
        from .proof import certify  # the certificates' algebra: proof mode only

        try:
            return certify(self.prepared.tester, row, found)
        except OutOfTime:
            raise
        except Exception:  # sympy failing to simplify is "not proved", not a crash
            return False

    def _not_in_span(
        self, verdict: EquationVerdict, residual: sympy.Expr, found: Membership
    ) -> EquationVerdict:
        prepared = self.prepared
        red = prepared.mech.reduction
        if verdict.kinematic and prepared.tester.is_zero(
            prepared.prepare(red.derivative(residual))[0]
        ):
            verdict.verdict = "undecided"
            verdict.reason = (
                "its time derivative follows from the constraints, but the "
                "constant of integration is not fixed by them"
            )
            return verdict
        if verdict.kinematic:
            integral = first_integral(prepared, verdict, residual)
            if integral is not None:
                return integral
        if prepared.mech.model.given_values:
            again = prepared.membership(residual, values=True)
            if again.status == "in_span":
                verdict.with_values = True
                return correct(verdict, again, "correct for the given values")
            if again.status == "zero":
                verdict.verdict, verdict.reason = "vacuous", "it restates a given value"
                return verdict
        if prepared.mech.model.initial and not found.approximate:
            from .trajectory import ON_TRAJECTORY, on_the_motion  # with initial: only

            there = on_the_motion(prepared, residual)  # θ'² from the energy put in
            if there is not None:
                verdict.row = None  # outside the span: it stands for nothing for every state
                if there == "vacuous":
                    verdict.verdict = "vacuous"
                    verdict.reason = f"{ON_TRAJECTORY} it reduces to 0 = 0"
                    return verdict
                verdict.verdict, verdict.reason = "combination", ON_TRAJECTORY
                verdict.on_trajectory = True
                return verdict
        if verdict.parsed.decimal:
            verdict.rounding = rounding(prepared, verdict.parsed.lhs, verdict.parsed.rhs)
            verdict.rounding = verdict.rounding or within_tolerance(prepared, residual)
        return self._unproven(verdict, residual, found)

    def _unproven(
        self, verdict: EquationVerdict, residual: sympy.Expr, found: Membership
    ) -> EquationVerdict:
        """Wrong — unless the test cannot prove it so (approximate values, implicit constraints)."""
        if found.approximate:
            verdict.verdict = "undecided"
            verdict.reason = (
                "it involves abs(), inverse trigonometric functions, logarithms or roots "
                "that the exact test cannot decide; " + float_opinion(self.prepared, residual)
            )
        elif self.prepared.mech.reduction.implicit:
            verdict.verdict = "undecided"
            verdict.reason = (
                "a constraint could not be solved for a coordinate, so the sample points do "
                "not satisfy it and the test cannot prove the equation wrong"
            )
        return verdict


def correct(verdict: EquationVerdict, found: Membership, note: str = "") -> EquationVerdict:
    """Mark a verdict correct: ``matches`` one reference row, or a ``combination``."""
    verdict.verdict = "matches" if found.proportional_to is not None else "combination"
    verdict.proportional_to = found.proportional_to
    verdict.involved = found.involved
    verdict.reason = note
    return verdict


def float_opinion(prepared: PreparedReference, residual: sympy.Expr) -> str:
    """The labelled fallback: what the float64 test says (reported, never a verdict)."""
    status = prepared.membership(residual, mode="fast").status
    if status in ("in_span", "zero"):
        return "a floating-point check finds it correct"
    if status == "not_in_span":
        return "a floating-point check finds it does not hold"
    return "a floating-point check cannot decide either"


def rounding(prepared: PreparedReference, lhs: sympy.Expr, rhs: sympy.Expr) -> str:
    """If replacing long decimals by nearby simple fractions makes ``lhs = rhs`` correct,
    say how — each decimal as it stands on its side (``1/3 for 0.3333333333``, not the
    negative it becomes in lhs − rhs)."""
    swaps, worst = {}, 0.0
    for r in lhs.atoms(sympy.Rational) | rhs.atoms(sympy.Rational):
        if int(r.q) <= 1000 or sympy.factorint(int(r.q)).keys() - {2, 5}:
            continue
        near = Fraction(int(r.p), int(r.q)).limit_denominator(1000)
        error = abs(float((Fraction(int(r.p), int(r.q)) - near) / near)) if near else 1.0
        if 0 < error <= 1e-6:
            swaps[r] = sympy.Rational(near.numerator, near.denominator)
            worst = max(worst, error)
    exact = lhs.xreplace(swaps) - rhs.xreplace(swaps)
    if not swaps:
        return ""
    right = prepared.membership(exact).status == "in_span"
    if not right and prepared.mech.model.given_values:  # 1000*1.3333333333 for w0*L^2/3
        right = prepared.membership(exact, values=True).status == "in_span"
    if not right:
        return ""
    pairs = ", ".join(f"{v} for {float(k)!r}" for k, v in swaps.items())
    return f"{pairs}, to {worst:.0e}"


def within_tolerance(prepared: PreparedReference, residual: sympy.Expr) -> str:
    """Where the scene gives values, whether a decimal equation holds, at them, within the
    problem's ``tolerance`` at the diagram's solution (``N = 2*9.81*0.866`` for m·g·cos 30°:
    off by 3e-5 of its largest term): a rounding to say so, in floats at two sample points
    — a note only, the verdict stays exact."""
    if not prepared.mech.model.given_values:
        return ""
    tolerance = float(prepared.mech.model.tolerance)
    tester = prepared.tester_for(values=True, mode="fast")
    row = tester.row(prepared.prepare(residual, values=True)[0])
    worst = 0.0
    for slot in range(len(SLOTS)):
        try:
            sample, values, linear = tester.evaluate(row, slot)
        except Resample:
            return ""
        off = off_the_solution(values, sample.reference) if linear else None
        if off is None or off > tolerance:
            return ""
        worst = max(worst, off)
    return (
        "exact values for its decimals (at the given values it is off by "
        f"{worst:.0e} of its largest term)"
    )


def first_integral(
    prepared: PreparedReference, verdict: EquationVerdict, residual: sympy.Expr
) -> EquationVerdict | None:
    """An energy (or momentum) equation: right if its time derivative follows (EQ 18)."""
    red = prepared.mech.reduction
    rate = red.derivative(residual)
    if prepared.membership(rate, instant=False).status not in ("in_span", "zero"):
        return None
    verdict.verdict, verdict.first_integral = "combination", True
    verdict.row = prepared.tester.row(prepared.prepare(rate)[0])  # the power equation it implies
    initial = prepared.mech.model.initial
    if not initial:
        verdict.reason = "its constant is not checked: the problem gives no initial: state"
        return verdict
    at_start = red.reduce(residual).xreplace(initial)
    if prepared.tester.is_zero(at_start):
        verdict.reason = "its constant matches the initial state"
    else:
        verdict.verdict = "wrong"
        verdict.reason = "its rate is right but its constant is not: at the initial state"
        verdict.reason += " the two sides differ"
    return verdict
