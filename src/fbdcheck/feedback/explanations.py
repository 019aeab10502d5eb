"""The feedback stage: what each equation is, and for a wrong one, what it missed.

A wrong equation is aimed at the reference equation sharing most of its
accelerations and coefficients; the candidate mistakes of that equation (then
of the others) are tested exactly, and the ones that explain it are named
(feedback.wording has the words). Otherwise the expected equation is shown.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import sympy

from ..deadline import OutOfTime, step_limit
from ..expressions import as_expr
from ..mechanics.dimensions import Dimension, DimensionMismatch
from ..mechanics.newton_euler import APPLIED, ReferenceEquation
from ..mechanics.trig import pythagorean as reduced
from ..verdicts import EquationVerdict, Judge
from .kinds import REGISTRY, Aim, Diagnosis, finding
from .wording import describe, has_trig_products, show, sum_name
from .written import decimals_written, written_name

if TYPE_CHECKING:  # a wrong equation's parts, loaded when one is explained
    from ..mechanics.mistakes import Mistake
    from ..verdicts.judge import AnswerVerdict
    from ..verdicts.projection import Projection
    from .repair import Repair


@dataclass
class Feedback:
    """What to say about one equation: the full ``message``, and the ``hint`` that names
    the kind of mistake without any term of the answer ("" where the message is one)."""

    target: str | None
    message: str
    diagnosis: list[Diagnosis] = field(default_factory=list)
    hint: str = ""
    aim: Aim | None = None


def tidy(expr: sympy.Expr, unknowns: list[sympy.Symbol]) -> sympy.Expr:
    """Collect an expression by the unknowns, each coefficient simplified (briefly)."""
    terms = sympy.collect(sympy.expand(expr), unknowns, evaluate=False)
    out = sympy.Integer(0)
    for key, coefficient in terms.items():
        try:
            with step_limit(0.5):
                coefficient = fewer_squares(coefficient)
                exact = reduced(coefficient)  # sin² + cos² = 1 and cancelled: no time limit
                if exact is not None and not has_trig_products(exact):  # decides its form
                    coefficient = exact
                else:
                    simpler = sympy.trigsimp(coefficient)
                    if _angles(simpler) <= _angles(coefficient):  # no sin(φ - 2θ) brought in
                        coefficient = simpler
                coefficient = sympy.factor(coefficient)
        except (OutOfTime, Exception):
            pass
        out += coefficient * key
    return out


def _angles(expr: sympy.Expr) -> set[sympy.Expr]:
    return {f.args[0] for f in expr.atoms(sympy.sin, sympy.cos, sympy.tan)}


def fewer_squares(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` expanded, with sin(x)² written 1 − cos(x)² (or cos(x)² as 1 − sin(x)²) for
    each angle where that leaves fewer terms: a 3D body's transport term holds
    ``sin(ψ)²·a + cos(ψ)²·a - a``, which is 0, in an expression too long for trigsimp.
    Exact: only the identity sin² + cos² = 1.

    >>> x, a = sympy.symbols("x a")
    >>> fewer_squares(a*sympy.sin(x)**2 + a*sympy.cos(x)**2 - a + sympy.sin(x))
    sin(x)
    """
    best = sympy.expand(expr)
    for angle in sorted(_angles(best), key=sympy.default_sort_key):
        for square, other in ((sympy.sin, sympy.cos), (sympy.cos, sympy.sin)):
            f = square(angle)
            written = best.replace(
                lambda e, f=f: e.is_Pow and e.base == f and e.exp.is_Integer and e.exp >= 2,
                lambda e, angle=angle, other=other: (
                    (1 - other(angle) ** 2) ** (int(e.exp) // 2) * e.base ** (int(e.exp) % 2)
                ),
            )
            written = sympy.expand(written)
            if len(sympy.Add.make_args(written)) < len(sympy.Add.make_args(best)):
                best = written
    return best


def equation_text(lhs: sympy.Expr, rhs: sympy.Expr, unknowns: list[sympy.Symbol]) -> str:
    """A reference equation for a student to read: ``lhs = rhs``, collected by unknowns."""
    return f"{show(tidy(lhs, unknowns))} = {show(tidy(rhs, unknowns))}"


def jaccard(a: set, b: set) -> float:
    return len(a & b) / len(a | b) if a | b else 1.0


def ranked_targets(verdict: EquationVerdict, judge: Judge) -> list[int]:
    """The reference equations, the one a wrong equation most resembles first.

    First by dimension (an equation in N·m is a moment equation, one in N a force
    equation, whatever it names), then by the accelerations it names in the
    diagram's own coordinates (θ'' points at a moment equation, x'' at a force
    equation), then by the number of coefficients that agree after scaling (a sign
    error or a missing term leaves the others intact), then by shared symbols.
    """
    if verdict.row is None or verdict.parsed.lhs is None or not judge.mech.reference:
        return []
    reference = judge.mech.reference
    written = (verdict.parsed.lhs - verdict.parsed.rhs).free_symbols
    agree = judge.tester.agreement(verdict.row)[: len(reference)]
    mine = verdict.row.expr.free_symbols
    dimension = students_dimension(verdict, judge)
    named = written & set(judge.accelerations)

    def score(i: int) -> tuple[bool, float, int, float]:
        accelerations = set(reference[i].accelerations)
        same = dimension is not None and dimension == dimensions[i]
        return (
            same,
            jaccard(named, accelerations) if named else 0.0,
            agree[i],
            jaccard(mine, judge.reference[i].free_symbols),
        )

    dimensions = [dimension_of(judge, r.lhs, r.rhs) for r in reference]
    return sorted(range(len(reference)), key=score, reverse=True)


def dimension_of(judge: Judge, lhs: sympy.Expr, rhs: sympy.Expr) -> Dimension | None:
    """The one dimension of an equation's terms (N, N·m …), or None: unknown, mixed, or a
    scene written in numbers."""
    dimensions = judge.mech.dimensions
    if dimensions.in_numbers:
        return None
    try:
        return dimensions.common([t for t in sympy.Add.make_args(lhs - rhs) if t != 0])
    except DimensionMismatch:
        return None


def numbers_for_givens(verdict: EquationVerdict, judge: Judge) -> bool:
    """Whether the equation's numbers may stand for given quantities (``9.81`` for g, which
    has a value; ``Ay + By = 2000`` for P = 2000 N): then its numbers' dimensions are not
    known, and none is claimed. A decimal may; so may a term that is a number alone in an
    equation written in numbers (naming none of the quantities that have values): in
    ``N = m*g*cos(beta) + 5``, g named, the 5 is a number of no dimension."""
    values = judge.mech.model.given_values
    if not values or verdict.parsed.lhs is None:
        return False
    if verdict.parsed.decimal:
        return True
    residual = sympy.expand(verdict.parsed.lhs - verdict.parsed.rhs)
    if residual.free_symbols & set(values):
        return False
    return any(t.is_number for t in sympy.Add.make_args(residual))


def students_dimension(verdict: EquationVerdict, judge: Judge) -> Dimension | None:
    """The dimension of the student's equation, or None: unknown, mixed or in numbers. Where
    its decimals may stand for given quantities, the terms without them decide."""
    lhs, rhs = verdict.parsed.lhs, verdict.parsed.rhs
    if lhs is None or rhs is None:
        return None
    if not numbers_for_givens(verdict, judge):
        return dimension_of(judge, lhs, rhs)
    terms = [t for t in sympy.Add.make_args(sympy.expand(lhs - rhs)) if not with_decimal(t)]
    if not terms or judge.mech.dimensions.in_numbers:
        return None
    try:
        return judge.mech.dimensions.common(terms)
    except DimensionMismatch:
        return None


def with_decimal(term: sympy.Expr) -> bool:
    """Whether a term's coefficient is one of the decimals written (``-981/200`` is 9.81/2),
    or, where none are known, has a denominator a decimal gives (a multiple of 5)."""
    coefficient = term.as_coeff_Mul()[0]
    if not coefficient.is_Rational or coefficient.is_integer:
        return False
    written = decimals_written()
    if not written:
        return coefficient.q % 5 == 0
    ratios = [coefficient / value for value in written]
    return any(abs(r.p) <= 12 and r.q <= 12 for r in ratios)


def mistakes_in(
    verdict: EquationVerdict,
    judge: Judge,
    ranked: list[int],
    others: Sequence[EquationVerdict] = (),
    across: bool = True,
) -> list[Mistake]:
    """The mistakes that explain a wrong equation, consistent with the student's ``others``
    that are correct, searched within the time limit: of the equation's own dimension, then
    (``across``) of another (:func:`across_dimensions`)."""
    if verdict.row is None:
        return []
    correct = correct_rows(others)
    targets = of_its_dimension(verdict, judge, ranked)
    pairs = targets[:2] if targets is not None else ranked[:1]
    try:
        with step_limit(judge.time_limit):
            found = judge.explanations(verdict.row, targets or ranked, correct, pairs)
            kept = [m for m in found if edits_what_was_written(m, verdict, judge)]
    except OutOfTime:
        return []
    if not kept and across:
        return across_dimensions(verdict, judge, ranked, others)
    return kept


def across_dimensions(
    verdict: EquationVerdict, judge: Judge, ranked: list[int], others: Sequence[EquationVerdict]
) -> list[Mistake]:
    """Where no slip of the equation's own dimension explains it: a reference equation of
    another dimension with a slip that *is* the equation, rescaled — ΣM_O without the
    pulley's inertia, over r: T1 = T2 (none where the dimension is unknown: every target
    was searched)."""
    targets = of_its_dimension(verdict, judge, ranked)
    rest = [i for i in ranked if targets and i not in targets]
    if verdict.row is None or not rest:
        return []
    try:
        with step_limit(judge.time_limit):
            found = judge.explanations(verdict.row, rest, correct_rows(others), [], exact_only=True)
    except OutOfTime:
        return []
    return [m for m in found if edits_what_was_written(m, verdict, judge)]


def correct_rows(others: Sequence[EquationVerdict]) -> list:
    """The rows of the student's correct equations of motion (not the kinematic ones)."""
    return [v.row for v in others if v.correct and v.row is not None and not v.kinematic]


def of_moments(verdict: EquationVerdict, judge: Judge, ranked: list[int]) -> int | None:
    """The first moment row among the equation's own dimension's targets, if they are all
    moment rows (an equation in N·m): the student may have taken moments about another
    point, whose slips (verdicts.search, about_another_point) come before another
    dimension's."""
    targets = of_its_dimension(verdict, judge, ranked)
    reference = judge.mech.reference
    if not targets or not all(reference[i].kind.is_moment for i in targets):
        return None
    return targets[0]


def of_its_dimension(verdict: EquationVerdict, judge: Judge, ranked: list[int]) -> list[int] | None:
    """The targets of the equation's own dimension, in rank order: an equation in N is
    explained by mistakes of force equations only (an edited moment equation divided by a
    length is no explanation), and one in N·m by moment equations. None where its
    dimension is unknown (every target is searched for one slip, the first for two)."""
    if verdict.parsed.lhs is None or verdict.parsed.rhs is None:
        return None
    mine = students_dimension(verdict, judge)
    if mine is None:
        return None
    reference = judge.mech.reference
    return [i for i in ranked if dimension_of(judge, reference[i].lhs, reference[i].rhs) == mine]


def edits_what_was_written(mistake: Mistake, verdict: EquationVerdict, judge: Judge) -> bool:
    """Whether the advice fits what the student wrote: "flip the sign of T*r" or "remove N"
    is no advice for an equation without T or N, nor "add its term -N" for one with N (a
    mistake can still match it, combined with other reference equations). Only unknown
    forces count: a term without one is taken as written or not as the mistake says; one
    with several (a 3D reaction's components) is written if any of them is, and left out
    if none is. Each slip of a pair must fit."""
    if mistake.together:
        return all(edits_what_was_written(m, verdict, judge) for m in mistake.together)
    if verdict.parsed.lhs is None or verdict.parsed.rhs is None:
        return True
    if mistake.kind == "moment_of_inertia":
        return not inertia_as_written(mistake, verdict, judge)
    unknowns = set(judge.mech.model.unknowns) - motion_unknowns(judge)
    named = (verdict.parsed.lhs - verdict.parsed.rhs).free_symbols
    if mistake.written is None:
        left_out = mistake.correct.free_symbols & unknowns if mistake.correct is not None else set()
        return not left_out or not left_out <= named
    forces = mistake.written.free_symbols & unknowns
    return not forces or bool(forces & named)


def inertia_as_written(mistake: Mistake, verdict: EquationVerdict, judge: Judge) -> bool:
    """Whether the student's inertia side is the diagram's (each acceleration's coefficient,
    in the free coordinates, that of I_C·α + m·r_QC × a_C, or its negative): then a scale
    between the sides is a slip of the applied side (``1/2*m*r^2*theta'' = T*r/2``), not a
    moment of inertia recalled wrongly."""
    eq = judge.mech.reference[mistake.row]
    side = sympy.expand(sympy.Add(*(t.expr for t in eq.terms if t.role not in APPLIED)))
    accelerations = side.free_symbols & set(judge.accelerations)
    if verdict.row is None:
        return False
    written = sympy.expand(verdict.row.expr)  # the equation as judged (prepared)
    return bool(accelerations) and any(
        all(sympy.expand(written.coeff(a) - sign * side.coeff(a)) == 0 for a in accelerations)
        for sign in (1, -1)
    )


def not_impending(verdict: EquationVerdict, judge: Judge, row: int) -> Feedback | None:
    """The feedback for ``F = mu*N`` where slip is not impending (:func:`friction_at_maximum`)."""
    limit_written = friction_at_maximum(verdict, judge)
    if limit_written is None:
        return None
    message = (
        f"slip is not impending here: {limit_written} (static friction |F| ≤ μ_s·N), "
        "not equal to it; find it from equilibrium and compare"
    )
    diagnosis = [finding("friction_not_impending", message)]
    diagnosis.append(finding("reference", reference_text(judge, row)))
    hint = REGISTRY["friction_not_impending"].hint
    return Feedback(judge.mech.reference[row].label, f"wrong: {message}", diagnosis, hint)


def friction_at_maximum(verdict: EquationVerdict, judge: Judge) -> str | None:
    """In statics, ``F = mu*N`` for two unknowns and a given μ: the friction F is then a
    force of the diagram below its maximum (``F is at most mu*N``), not at it."""
    model = judge.mech.model
    if model.coordinates or verdict.parsed.lhs is None or verdict.parsed.rhs is None:
        return None
    residual = verdict.parsed.lhs - verdict.parsed.rhs
    unknowns = [u for u in model.unknowns if u in residual.free_symbols]
    mus = [s for name, s in model.given.items() if name.lower().startswith("mu")]
    for mu in mus:
        for f in unknowns:
            for n in unknowns:
                for sign in (1, -1):
                    if f == n:
                        continue
                    ratio = sympy.cancel(residual / (f - sign * mu * n))
                    if ratio != 0 and not ratio.free_symbols & set(model.unknowns):
                        return f"{f} is at most {show(mu * n)}"
    return None


def motion_unknowns(judge: Judge) -> set[sympy.Symbol]:
    """Over an impact, the unknowns of the velocities after (not forces: they are in the
    momentum terms, which a slip of a force does not touch)."""
    impact = judge.mech.model.impact
    if impact is None:
        return set()
    return {
        s
        for m in impact.values()
        for c in (*m.velocity_after, m.omega_after)
        for s in as_expr(c).free_symbols
    }


def constraint_attempt(verdict: EquationVerdict, judge: Judge) -> str | None:
    """The constraint a wrong acceleration-level relation restates, if it is one.

    It names accelerations, no unknown force, and no constant the constraints
    do not use (so ``y2'' = y1''`` qualifies, ``m*y1'' = m*g`` does not).
    """
    if verdict.parsed.lhs is None or not judge.mech.model.constraints:
        return None
    written = (verdict.parsed.lhs - verdict.parsed.rhs).free_symbols
    if not written & set(judge.accelerations) or written & set(judge.mech.model.unknowns):
        return None
    constants = {s for s in written if str(s).rstrip("'") not in judge.mech.model.coordinates}
    best, best_score = None, 0.0
    for node, residual in judge.mech.model.constraints:
        if not constants <= residual.free_symbols:
            continue
        coordinates = {str(s).rstrip("'") for s in residual.free_symbols}
        named = {str(s).rstrip("'") for s in written} - {str(c) for c in constants}
        score = jaccard(named, coordinates & set(judge.mech.model.coordinates))
        if score > best_score:
            best, best_score = node.text, score
    return best


PROVED = "proved symbolically"  # --check proof made a certificate of the exact finding
ENERGY_WRONG = (
    "wrong: as an energy equation its time derivative does not follow from the equations of "
    "motion — {} work here, so T + V is not constant: include that work (work and energy, "
    "W_nc = ΔT + ΔV)"
)
ENERGY_WRONG_CONSERVATIVE = (
    "wrong: as an energy equation its time derivative does not follow from the equations of "
    "motion; the forces here do no net non-conservative work, so check T (½·m·v_C² + "
    "½·I_C·ω² per body) and V (m·g·h of the weights, ½·k·δ² of the springs)"
)


def looks_like_energy(verdict: EquationVerdict, speeds: Collection[sympy.Symbol] = ()) -> bool:
    """A relation with a product of rates (x'^2, x'*theta'; a generalized speed is a rate:
    w1^2): meant as T + V = const."""
    if verdict.parsed.lhs is None:
        return False
    residual = sympy.expand(verdict.parsed.lhs - verdict.parsed.rhs)
    rates = [s for s in residual.free_symbols if str(s).endswith("'") or s in speeds]
    if not rates:
        return False
    return (
        sympy.Poly(residual, *rates).total_degree() >= 2 if residual.is_polynomial(*rates) else True
    )


def wrong(
    verdict: EquationVerdict,
    judge: Judge,
    ranked: list[int],
    others: Sequence[EquationVerdict] = (),
) -> Feedback:
    """A wrong equation: an energy slip, a kinematic one, rounding, or the named mistakes of
    the reference equation it was aimed at (else that equation, shown)."""
    if verdict.kinematic and looks_like_energy(verdict, judge.mech.model.speeds.keys()):
        working = judge.working_forces()
        if working:
            names = ", ".join(working)
            message = ENERGY_WRONG.format(f"{names} {'does' if len(working) == 1 else 'do'}")
        else:
            message = ENERGY_WRONG_CONSERVATIVE
        return Feedback("energy", message, [finding("energy", message)], aim=Aim("energy"))
    if verdict.kinematic:
        message = "wrong: this kinematic relation does not follow from the constraints"
        return Feedback("constraints", message, aim=Aim("constraint"))
    explained = slips_of(verdict, judge, ranked, others)
    if isinstance(explained, Feedback):
        return explained
    found, projection = explained
    row = found[0].row if found else ranked[0]
    ref = judge.mech.reference[row]
    if projection is not None and about_another_point(projection, ref):
        ref = projection.equation  # its label: moments about the student's own point
    fixed = repaired(verdict, judge, found, projection)
    expected = repaired_text(fixed) if fixed is not None else reference_text(judge, row)
    factors = fixed.multipliers if fixed is not None else None
    if projection is not None:
        factors = projection.multipliers
    where = direction_name(judge, row, factors, verdict) if factors is not None else None
    diagnosis = diagnoses(found, judge, fixed, projection, where, verdict)
    mismatch = (
        None
        if numbers_for_givens(verdict, judge)
        else judge.mech.dimensions.equation(verdict.parsed.lhs, verdict.parsed.rhs)
    )
    if mismatch is not None:
        diagnosis.append(finding("dimension", f"dimensions disagree: {mismatch.text(show)}"))
    diagnosis.append(finding("reference", expected))
    aim = aim_of(judge, row, where, expected, ref.point)
    if verdict.rounding:
        hint = f"matches if you meant {verdict.rounding} — rounding? Write the exact value."
        rounding = finding("rounding", hint)
        return Feedback(
            ref.label,
            f"wrong as written, but it {hint}",
            [rounding, *diagnosis],
            rounding.hint,
            aim,
        )
    if found or mismatch is not None:
        slips = diagnosis[: len(found[0].together) if found and found[0].together else 1]
        message = "wrong: " + "; and ".join(d.message for d in slips)
        hint = "wrong: " + "; and ".join(d.hint for d in slips)
        return Feedback(ref.label, message, diagnosis, hint, aim)
    aimed = f"wrong: it does not follow from the free-body diagram; it looks aimed at {ref.label}"
    return Feedback(ref.label, f"{aimed}, which reads {expected}", diagnosis, aimed, aim)


def slips_of(
    verdict: EquationVerdict, judge: Judge, ranked: list[int], others: Sequence[EquationVerdict]
) -> tuple[list[Mistake], Projection | None] | Feedback:
    """The slips that explain a wrong equation, and the student's own direction or moment
    point they are in (:class:`Projection`): the reference's equations of its dimension
    first; for an equation in N·m then moments about another point, then another dimension;
    for any other, then another dimension, then a direction of the student's own. Or, where
    none explains it, the feedback of friction taken at its limit where slip is not
    impending."""
    moments = None if verdict.rounding else of_moments(verdict, judge, ranked)
    found = [] if verdict.rounding else mistakes_in(verdict, judge, ranked, others, moments is None)
    projection = None
    if moments is not None and not found:  # about another point first, then another dimension
        found, projection = projected_mistakes(verdict, judge, moments)
        if not found:
            found = across_dimensions(verdict, judge, ranked, others)
    if not found and (impending := not_impending(verdict, judge, ranked[0])) is not None:
        return impending
    if moments is None:
        found, projection = along_their_direction(verdict, judge, ranked[0], found)
    return found, projection


def along_their_direction(
    verdict: EquationVerdict, judge: Judge, row: int, found: list[Mistake]
) -> tuple[list[Mistake], Projection | None]:
    """The mistakes to report, and the student's direction they are along: where the
    reference's own rows explain nothing, a slip along a direction of the student's own
    (``N = m*g`` normal to an incline); else ``found`` as it is."""
    if verdict.rounding or found:
        return found, None
    return projected_mistakes(verdict, judge, row)


def repaired(
    verdict: EquationVerdict, judge: Judge, found: list[Mistake], projection: Projection | None
) -> Repair | None:
    """The first mistake found, in the student's terms (:mod:`.repair`, loaded here: only a
    wrong equation needs it); None if none was found."""
    if not found:
        return None
    from .repair import repair

    return repair(verdict, judge, found[0], projection)


def reference_text(judge: Judge, row: int) -> str:
    """Reference equation ``row`` as a student reads it (tidied once per scene)."""
    key = ("reference text", row)
    if key not in judge.memo:  # tidying takes trigsimp: once per reference equation
        ref = judge.mech.reference[row]
        lhs, rhs = ref.lhs, ref.rhs
        if ref.kind.value == "restitution":  # 0 = after + e·before: after = −e·before
            part = {t.role: t.expr for t in ref.terms}
            lhs, rhs = part["separation"], -part["approach"]
        judge.memo[key] = equation_text(lhs, rhs, judge.unknowns)
    return judge.memo[key]


def about_another_point(projection: Projection, row: ReferenceEquation) -> bool:
    """Whether a projection is the moments about a point of the student's own, not the one
    ``row`` (of its combination) is about."""
    return projection.equation.kind.is_moment and projection.equation.point != row.point


def repaired_text(fixed: Repair) -> str:
    """The student's equation with the slip fixed: ``m*x'' = g*m*sin(beta) - F``."""
    return f"{show(fixed.lhs)} = {show(fixed.rhs)}"


def described(
    m: Mistake,
    judge: Judge,
    fixed: Repair | None,
    projection: Projection | None,
    where: str | None,
) -> Diagnosis:
    """A mistake's diagnosis, its terms as they read in the student's equation if repaired,
    in the sum they wrote (``where``, when it is along a direction of their own)."""
    eq = projection.equation if projection is not None else judge.mech.reference[m.row]
    if projection is not None and where is None:
        own = judge.mech.reference[m.row]
        where = sum_name(eq if about_another_point(projection, own) else own)
    if fixed is None:
        return describe(m, eq, where)
    return describe(in_students_terms(m, fixed), eq, where)


def diagnoses(
    found: list[Mistake],
    judge: Judge,
    fixed: Repair | None,
    projection: Projection | None,
    where: str | None,
    verdict: EquationVerdict | None = None,
) -> list[Diagnosis]:
    """A diagnosis per slip: the first mistake's in the student's terms (both slips of a
    pair, each with its own term); each other explanation in the student's terms too where
    its own repair is found (``verdict`` given), else as the reference has them. (``By*L/2 -
    P*L/2 = 0`` is P's arm doubled, or B's halved: "By*L/4, not By*L/2", as written, not the
    reference's "By*L/2, not By*L".)"""
    out: list[Diagnosis] = []
    if found and found[0].together:  # two slips: that pair (other pairs are alternatives)
        found = found[:1]
    for i, m in enumerate(found):
        if m.together and i == 0 and fixed is not None:
            out += [
                describe(
                    in_students_terms(p, fixed, change),
                    judge.mech.reference[p.row],
                    where,
                )
                for p, (_, change) in zip(m.together, fixed.changes, strict=True)
            ]
        elif m.together:
            out += [describe(p, judge.mech.reference[p.row], where) for p in m.together]
        else:
            own = fixed if i == 0 else alternative_repair(verdict, judge, m, projection)
            out.append(described(m, judge, own, projection, where))
    return out


def alternative_repair(
    verdict: EquationVerdict | None, judge: Judge, m: Mistake, projection: Projection | None
) -> Repair | None:
    """Another explanation's own repair of the student's equation (None without one)."""
    if verdict is None:
        return None
    from .repair import repair  # a wrong equation's, loaded with it

    return repair(verdict, judge, m, projection)


def projected_mistakes(
    verdict: EquationVerdict, judge: Judge, row: int
) -> tuple[list[Mistake], Projection | None]:
    """The mistakes along a direction of the student's own (verdicts.projection), if the
    reference's own rows explain nothing."""
    if verdict.parsed.lhs is None or verdict.parsed.rhs is None:
        return [], None
    try:
        found = judge.projected(verdict.parsed.lhs - verdict.parsed.rhs, row)
    except OutOfTime:
        return [], None
    kept = [(m, p) for m, p in found if edits_what_was_written(m, verdict, judge)]
    if not kept:
        return [], None
    return [m for m, _ in kept], kept[0][1]


def in_students_terms(m: Mistake, fixed: Repair, change: sympy.Expr | None = None) -> Mistake:
    """The mistake with its right and wrong terms scaled to the student's equation: the
    factor that turns the reference's change into what the repair adds to their side for
    this slip (``change``; the whole repair's change by default)."""
    change = fixed.change if change is None else change
    base = (m.correct if m.correct is not None else 0) - (m.written if m.written is not None else 0)
    if base == 0:
        return m
    try:
        with step_limit(0.5):
            scale = sympy.cancel(change / base)
    except (OutOfTime, ArithmeticError):
        return m
    if sympy.count_ops(scale) > 8:  # not one factor: several rows' terms combined
        return replace(m, correct=change, written=None) if m.written is None else m
    return replace(
        m,
        correct=scale * m.correct if m.correct is not None else None,
        written=scale * m.written if m.written is not None else None,
    )


def direction_name(
    judge: Judge, row: int, factors: dict[int, sympy.Expr], verdict: EquationVerdict
) -> str | None:
    """The sum the student wrote, when it is along a direction of their own: ``ΣF along
    [sin(beta), cos(beta)] on block`` (None when it is along the reference's own axis).

    The direction is the factors of the body's rows of that kind, without a common factor,
    and turned so that the student's forces side reads ΣF·n (inertia on the left: −c)."""
    eq = judge.mech.reference[row]
    same = [
        i for i, r in enumerate(judge.mech.reference)
        if r.body == eq.body and r.kind.is_force == eq.kind.is_force and r.point == eq.point
    ]  # fmt: skip
    if sum(1 for i in same if factors.get(i, 0) != 0) <= 1:
        return None
    cosines = [factors.get(i, sympy.Integer(0)) for i in same]
    accelerations = set(judge.accelerations)
    lhs, rhs = verdict.parsed.lhs, verdict.parsed.rhs
    if lhs is not None and rhs is not None:
        if lhs.free_symbols & accelerations and not rhs.free_symbols & accelerations:
            cosines = [-c for c in cosines]
    try:
        with step_limit(0.5):
            common = functools.reduce(sympy.gcd, cosines)
            cosines = [sympy.factor(sympy.trigsimp(c / common)) for c in cosines]
    except (OutOfTime, ArithmeticError, sympy.PolynomialError):
        pass
    text = ", ".join(show(c) for c in cosines)
    what = "ΣF" if eq.kind.is_force else f"ΣM_{written_name(eq.point or 'C')}"
    return f"{what} along [{text}] on {eq.body}"


def aim_of(
    judge: Judge, row: int, where: str | None, expected: str, point: str | None = None
) -> Aim:
    """What the wrong equation was aimed at, for the JSON diagnosis: its quantity, body,
    direction (an axis, or the student's own ``[sin(beta), cos(beta)]``) and point (the
    row's, or ``point``: the student's own)."""
    eq = judge.mech.reference[row]
    if eq.kind.is_moment and point is not None:
        eq = dataclasses.replace(eq, point=point)
    along = where.split(" along ", 1)[1].rsplit(" on ", 1)[0] if where else (eq.kind.axis or "")
    return Aim(
        "force" if eq.kind.is_force else "moment",
        eq.body,
        along,
        "" if eq.kind.is_force else (eq.point or "C"),
        expected,
    )


def explain(
    verdict: EquationVerdict, judge: Judge, others: Sequence[EquationVerdict] = ()
) -> Feedback:
    """The target label, a one-line message and any diagnoses for one equation verdict;
    a wrong one's diagnoses are consistent with the ``others`` of the file that are
    correct."""
    labels = judge.labels
    notes = "".join(f" (assumes {a})" for a in verdict.assumptions)
    if verdict.reason and verdict.verdict in ("matches", "combination"):
        notes += f" ({verdict.reason})"
    if verdict.proved and verdict.verdict in ("matches", "combination"):
        notes += f" ({PROVED})"
    kind = verdict.verdict
    if kind == "matches" and verdict.kinematic:
        return Feedback(
            "constraints", "correct kinematics: it follows from the constraints" + notes
        )
    if kind == "matches":
        index = verdict.proportional_to
        label = labels[index] if index is not None else None
        return Feedback(label, f"matches {label}" + notes)
    if verdict.first_integral and kind == "combination":
        return Feedback(
            "energy",
            "correct first integral (an energy or momentum equation): its time derivative "
            f"is a combination of the equations of motion{notes}",
        )
    if verdict.first_integral:
        return Feedback("energy", f"wrong: {verdict.reason}", aim=Aim("energy"))
    if kind == "combination" and verdict.on_trajectory:
        from ..verdicts.trajectory import ON_TRAJECTORY  # with initial: only

        return Feedback(
            None,
            f"correct {ON_TRAJECTORY}: it holds where the scene's first integrals keep "
            "their initial values, not for every state — a rate put in from them"
            + "".join(f" (assumes {a})" for a in verdict.assumptions),
        )
    if kind == "combination":
        used = ", ".join(labels[i] for i in verdict.involved) or "the reference equations"
        return Feedback(None, f"correct: a combination of {used}" + notes)
    if kind == "wrong" and (constraint := constraint_attempt(verdict, judge)):
        message = (
            f"wrong: it does not follow from the constraint {constraint} "
            "(differentiated to acceleration level)"
        )
        return Feedback("constraints", message, aim=Aim("constraint"))
    if kind == "wrong":
        ranked = ranked_targets(verdict, judge)
        if not ranked:
            return Feedback(None, "wrong: it does not follow from the free-body diagram")
        return wrong(verdict, judge, ranked, others)
    if kind == "vacuous":
        return Feedback(None, f"vacuous: {verdict.reason}; it carries no information")
    if kind == "undecided":
        return Feedback(None, f"undecided: {verdict.reason}")
    return Feedback(None, f"cannot parse: {verdict.reason}")


def explain_answer(answer: AnswerVerdict, judge: Judge) -> list[Diagnosis]:
    """For a wrong answer, the mistakes that would give it: ``what you get if ...``. A
    mistake in several equations at once is named without the term of the one it was made
    from (an answer is solved from all of them)."""
    out = []
    for m in answer.mistakes:
        d = describe(replace(m, correct=None) if m.also else m, judge.mech.reference[m.row])
        out.append(replace(d, message=f"this is what you get if {d.message}"))
    return out
