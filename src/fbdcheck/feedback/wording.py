"""What to tell a student about a mistake the verdict engine found (docs/feedback.md).

Every message says what to change, in the student's own symbols, and names the
concept with the formula behind it (docs/physics.md). Each kind is registered here
(feedback.kinds), in the order of docs/feedback.md: a message function for a
kind of :class:`Mistake`, a declaration for a kind worded elsewhere. The
docstrings are the kinds' sections of docs/feedback.md.
"""

from __future__ import annotations

import functools
from fractions import Fraction
from typing import TYPE_CHECKING

from ..deadline import OutOfTime, step_limit
from .kinds import REGISTRY, Diagnosis, declare, diagnosis

if TYPE_CHECKING:  # the registry needs neither mechanics nor sympy: a rubric reads it
    import sympy

    from ..mechanics.mistakes import Mistake
    from ..mechanics.newton_euler import ReferenceEquation

HALF, QUARTER = Fraction(1, 2), Fraction(1, 4)

__all__ = ["KINDS", "REGISTRY", "Diagnosis", "describe", "show", "simple", "sum_name"]


def show(expr: sympy.Expr) -> str:
    """An expression in the input syntax: ``3*R^2*m*theta''/2``, with the numbers the
    student wrote as decimals printed as written, and against a key in their own unknowns
    (feedback.written)."""
    from .written import in_students_names

    return _printer().doprint(in_students_names(expr)).replace("**", "^")


def named(name: str) -> str:
    """A name of the scene (a coordinate, a point) as the student wrote it: ``θ``, not
    ``theta`` (feedback.written)."""
    from .written import written_name

    return written_name(name)


@functools.cache
def _printer():  # sympy is imported when something is shown, not with the registry
    from sympy.printing.str import StrPrinter

    from .written import show_number, written_name

    class AsWritten(StrPrinter):
        """sympy's input syntax, with decimals and names as the student wrote them."""

        def _print_Symbol(self, expr):
            return written_name(super()._print_Symbol(expr))

        def _print_Rational(self, expr):
            return show_number(expr) or super()._print_Rational(expr)

        def _print_Mul(self, expr):
            coefficient, rest = expr.as_coeff_Mul()
            written = show_number(coefficient) if coefficient.is_Rational else None
            if written is None or coefficient in (1, -1):
                return super()._print_Mul(expr)
            sign, digits = ("-", written[1:]) if written.startswith("-") else ("", written)
            return f"{sign}{digits}*{self.parenthesize(rest, 50, strict=True)}"

    return AsWritten({"order": None})


@functools.lru_cache(maxsize=8192)
def simple(expr: sympy.Expr) -> sympy.Expr:
    """A term as short as a brief trigsimp makes it (a student reads it); remembered, since a
    key's mistakes are described again for every submission graded against it. The angles
    it does not depend on are taken out first, exactly (feedback.angles): a term in the
    speeds reads so whether or not trigsimp would have finished in its time."""
    import sympy

    from .angles import without_idle_angles

    try:
        with step_limit(0.5):
            expanded = without_idle_angles(sympy.expand(expr))
            if not has_trig_products(expanded):  # trigsimp would find nothing, slowly
                return sympy.factor(expanded)
            return sympy.factor(sympy.trigsimp(expanded))
    except (OutOfTime, Exception):
        return expr


def has_trig_products(expr: sympy.Expr) -> bool:
    """Whether a term holds a product or power of sines and cosines, or one in a
    denominator — where ``sin² + cos² = 1`` may shorten it."""
    import sympy

    for term in sympy.Add.make_args(expr):
        factors = [
            (f.exp if isinstance(f, sympy.Pow) else 1, f.base if isinstance(f, sympy.Pow) else f)
            for f in sympy.Mul.make_args(term)
        ]
        trig = [(e, b) for e, b in factors if b.has(sympy.sin, sympy.cos, sympy.tan)]
        if len(trig) > 1 or any(e != 1 or isinstance(b, sympy.Add) for e, b in trig):
            return True
    return False


def rates_in(expr: sympy.Expr) -> list[str]:
    """The first-derivative rates in an expression, by name: ``["theta'"]``."""
    return sorted(str(s) for s in expr.free_symbols if str(s).endswith("'") and "''" not in str(s))


def sum_name(eq: ReferenceEquation) -> str:
    """``ΣF_x on disk``, ``ΣM_P on disk``, ``ΣM_O on top along its x axis``; over an impact
    ``the restitution at P``, ``the impulse and momentum along x on disk`` and ``the angular
    impulse and momentum about P on disk`` (no forces summed over an instant)."""
    if eq.kind.value == "restitution":  # (the kind's value: no mechanics imported here)
        return f"the restitution at {eq.point}"
    along = f" along its {eq.kind.axis} axis" if eq.kind.axis is not None else ""
    if eq.impulsive and eq.kind.is_force:
        return f"the impulse and momentum along {eq.kind.axis} on {eq.body}"
    if eq.impulsive:
        return f"the angular impulse and momentum about {eq.point} on {eq.body}{along}"
    if eq.kind.is_force:
        return f"ΣF_{eq.kind.axis} on {eq.body}"
    return f"ΣM_{named(about(eq))} on {eq.body}{along}"  # the body: check.as_declared


def right(m: Mistake) -> str:
    """The right term, as a student reads it ("" if the mistake has none)."""
    return show(simple(m.correct)) if m.correct is not None else ""


def wrote(m: Mistake) -> str:
    """The mistaken term, as a student reads it ("" if it was left out)."""
    return show(simple(m.written)) if m.written is not None else ""


def about(eq: ReferenceEquation) -> str:
    """The point a moment equation is about (C for the centre of mass)."""
    return eq.point or "C"


def describe(m: Mistake, eq: ReferenceEquation, where: str | None = None) -> Diagnosis:
    """The diagnosis of one mistake of reference equation ``eq``, e.g. ``friction is missing
    from ΣF_x on disk: add its term -F``; ``where`` names the sum the student wrote when it
    is not the reference's own (``ΣF along [cos(beta), -sin(beta)] on block``)."""
    if where is None:
        where = sum_name(eq) if not m.also else f"the equations of {eq.body}"
    entry = REGISTRY.get(m.kind)
    if entry is None or entry.words is None:  # pragma: no cover - every made kind has words
        return Diagnosis(m.kind, f"{m.kind} in {where}")
    point = (m.point or about(eq)) if eq.kind.is_moment else m.point
    facts = {"subject": m.subject, "where": where, "body": eq.body, "point": point}
    hint = entry.hinted(**facts, about=about(eq) if eq.kind.is_moment else "")
    if m.kind == "parallel_axis" and m.point and m.point != about(eq):  # I_P about C
        hint = (
            f"the moment of inertia about {m.point} is used where the one about the centre of "
            "mass belongs — see the parallel-axis theorem (I_P = I_C + m·d²)"
        )
    return Diagnosis(m.kind, entry.words(m, eq, where), m.subject, hint, right(m) or wrote(m))


@diagnosis(
    "sign",
    partial=HALF,
    hint="{subject} has the wrong sign in {where}: which way does it act, relative to the "
    "positive direction of your other terms?",
)
def sign(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A force or couple with the wrong sign relative to the other terms; a damped spring's
    elastic force k·(ℓ − ℓ0) and damping c·ℓ' each count as a term of their own (the
    damping alone left out is `missing_force`). `rolling-disk-icr`,
    `m*x'' = m*g*sin(beta) + F`:

    > friction has the wrong sign in ΣF_x on disk: flip the sign of its term (F) relative to
    > the other terms

    `spring-mass-damper`, `m*x'' - c*x' + k*(x - l0) = 0`:

    > the damping of spring mount has the wrong sign in ΣF_x on block: flip the sign of its
    > term (c*x') relative to the other terms
    """
    return (
        f"{m.subject} has the wrong sign in {where}: flip the sign of its term "
        f"({right(m).removeprefix('-')}) relative to the other terms"
    )


@diagnosis(
    "missing_force",
    partial=QUARTER,
    diagram="friction on disk at P is missing from your diagram (the key has [-F, 0])",
    hint="a force is missing from {where}: go through the free-body diagram of {body} "
    "force by force",
)
def missing_force(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A force left out of a sum. `rolling-disk-icr`, `m*x'' = m*g*sin(beta)`:

    > friction is missing from ΣF_x on disk: add its term -F
    """
    return f"{m.subject} is missing from {where}: add its term {right(m)}"


@diagnosis(
    "missing_couple",
    diagram="the couple motor on wheel is missing from your diagram (the key has -tau)",
    hint="a couple is missing from {where}: a couple adds the same moment about every point",
)
def missing_couple(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A couple left out of a moment equation. `driven-wheel`, `1/2*m*R^2*theta'' = -F*R`:

    > the couple motor is missing from ΣM_C on wheel: add its term -tau (a couple's moment is
    > the same about every point)
    """
    return (
        f"the couple {m.subject} is missing from {where}: add its term {right(m)}"
        " (a couple's moment is the same about every point)"
    )


@diagnosis(
    "extra_force",
    partial=QUARTER,
    diagram="drag on disk at C is not in the key's diagram",
    extra=True,
    hint="{where} has a force that does not act on {body}: each body's equations take only "
    "the forces on that body",
)
def extra_force(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A force on another body put into this body's sum. `atwood-massive-pulley`,
    `m1*y1'' = m1*g - T1 + T2`:

    > strand2_on_pulley acts on pulley, not on block1: remove its term -T2 from ΣF_y on block1
    > (each body's equations take only the forces on that body)
    """
    return (
        f"{m.subject} acts on {m.point}, not on {eq.body}: remove its term {wrote(m)} from "
        f"{where} (each body's equations take only the forces on that body)"
    )


@diagnosis(
    "parallel_axis",
    partial=HALF,
    hint="the moment of inertia about {point} is not I_C — see the parallel-axis theorem "
    "(I_P = I_C + m·d²)",
)
def parallel_axis(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """I_C used where the moment of inertia about the moment point belongs
    (I_Q = I_C + m·d²), or I about another point used about C.
    `rolling-disk-icr`, `1/2*m*R^2*theta'' = m*g*R*sin(beta)`:

    > the moment of inertia about ICR is I_C + m·d² (parallel-axis theorem): the m·d²·α term
    > -R^2*m*theta'' is missing from ΣM_ICR on disk

    In 3D, about a fixed point O of the body, the parallel-axis part of Euler's equations
    (a rod hinged at O, ``m*L^2/12*w1' - m*L^2/12*w2*w3 = -m*g*L/2*sin(theta)``):

    > the moment of inertia about O is I_C + m·(d²·1 − d·dᵀ) (parallel-axis theorem): its
    > part of I_O·α + ω × (I_O·ω), L^2*m*w1'/4 - L^2*m*w2*w3/4, is missing from ΣM_O on
    > rod along its x axis

    Over an impact the term is m·d²·ω (of the angular momentum's jump): `ballistic-pendulum`,
    `mb*v0*d = (M*L^2/12 + mb*d^2)*w`:

    > the moment of inertia about O is I_C + m·d² (parallel-axis theorem): the m·d²·ω term
    > L^2*M*w/4 is missing from the angular impulse and momentum about O on rod
    """
    if m.point and m.point != about(eq):
        return (
            f"the moment of inertia about {m.point} is used where the one about the centre of "
            f"mass belongs: remove {show(simple(m.written - m.correct))} "  # type: ignore[operator]
            "(parallel-axis theorem, I_P = I_C + m·d²: the m·d² part is already in the "
            "m·r_PC × a_C term of ΣM_P = I_C·α + m·r_PC × a_C)"
        )
    if m.detail == "euler":
        import sympy

        point = named(about(eq))
        return (
            f"the moment of inertia about {point} is I_C + m·(d²·1 − d·dᵀ) (parallel-axis "
            f"theorem): its part of I_{point}·α + ω × (I_{point}·ω), "
            f"{show(sympy.expand(simple(m.correct)))}, is missing from {where}"
        )
    rate = "ω" if eq.impulsive else "α"  # over an impact: the jump in the angular momentum
    return (
        f"the moment of inertia about {about(eq)} is I_C + m·d² (parallel-axis theorem): the "
        f"m·d²·{rate} term {right(m)} is missing from {where}"
    )


@diagnosis(
    "missing_transport_term",
    hint="ΣM = I·α does not hold about {point} here: what does the acceleration of the centre "
    "of mass add to the moment equation?",
)
def missing_transport_term(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """Moments about a point that is neither the centre of mass nor a valid
    instantaneous centre without m·r_QC × a_C. `double-pendulum-rods`,
    rod 2 about the moving joint J, `-m*g*L/2*sin(theta2) = m*L^2/3*theta2''`:

    > ΣM = I·α about J holds only about the centre of mass or a valid instantaneous centre;
    > about J the term L^2*m*(-theta1'^2*sin(theta1 - theta2) + theta1''*cos(theta1 -
    > theta2))/2 is missing — use ΣM_Q = I_C·α + m·r_QC × a_C, which holds about every point
    > Q (docs/physics.md, moments about any point)
    """
    q = named(about(eq))
    if m.detail == "eq8":
        return (
            f"ΣM = I·α about {q} holds only about the centre of mass or a valid "
            f"instantaneous centre; about {q} the term {right(m)} is missing — use "
            "ΣM_Q = I_C·α + m·r_QC × a_C, which holds about every point Q (docs/physics.md, "
            "moments about any point)"
        )
    return (
        f"about {q} the moment equation needs the term m·r_{q}C × a_C = {right(m)} (ΣM_Q = "
        "I_C·α + m·r_QC × a_C holds about every point Q; the last term vanishes only about "
        "the centre of mass or where r_QC lies along a_C)"
    )


@diagnosis(
    "icr_misuse",
    hint="ΣM_ICR = I_ICR·α holds only when the contact point's acceleration points at the centre "
    "of mass: does it here?",
)
def icr_misuse(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """ΣM_ICR = I_ICR·α used where it does not hold, with the reason and when
    it would. `unbalanced-wheel`, about the contact point without the
    `m*R*e*sin(theta)*theta'^2` term:

    > ΣM_ICR = I_ICR·α does not hold here: the contact point's acceleration is not along the
    > line to the centre of mass, so m·r_ICR,C × a_ICR = R*e*m*theta'^2*sin(theta) is
    > missing. ΣM_ICR = I_ICR·α holds only when that term vanishes — e.g. the centre of mass
    > at the geometric centre (here it does when theta' = 0); otherwise use ΣM_Q = I_C·α +
    > m·r_QC × a_C or moments about C (docs/physics.md, moments about the contact point)
    """
    rates = rates_in(m.correct) if m.correct is not None else []
    when = f" (here it does when {' = '.join(rates)} = 0)" if rates else ""
    return (
        "ΣM_ICR = I_ICR·α does not hold here: the contact point's acceleration is not along "
        f"the line to the centre of mass, so m·r_ICR,C × a_ICR = {right(m)} is missing. "
        "ΣM_ICR = I_ICR·α holds only when that term vanishes — e.g. the centre of mass at the "
        f"geometric centre{when}; otherwise use ΣM_Q = I_C·α + m·r_QC × a_C or moments about "
        "C (docs/physics.md, moments about the contact point)"
    )


@diagnosis(
    "missing_centripetal",
    partial=HALF,
    hint="part of the acceleration is missing from {where}: a point moving on a circle "
    "accelerates towards its centre (r·ω²)",
)
def missing_centripetal(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The centripetal part of an acceleration left out (a rate squared, or Ω² of a
    prescribed rotation). `unbalanced-wheel`, `F = m*(R*theta'' + e*cos(theta)*theta'')`:

    > the centripetal part of the acceleration is missing from ΣF_x on wheel:
    > -e*m*theta'^2*sin(theta) (a point on a rotating body accelerates towards the centre at
    > r·ω²)

    Where the body's motion has two rates or more, the centripetal part of one of them alone
    is looked for in all of its equations too, and named: a spherical pendulum's radial
    equation without the azimuth's part, `T - m*g*cos(theta) = m*L*theta'^2`, is "the
    centripetal part of the acceleration, in phi'^2, is missing from ΣF along [...] on bob".
    """
    part = f"the centripetal part of the acceleration, in {m.detail}^2," if m.detail else ""
    term = f": {right(m)}" if m.correct is not None else ""
    return (
        f"{part or 'the centripetal part of the acceleration'} is missing from {where}{term} "
        "(a point on a rotating body accelerates towards the centre at r·ω²)"
    )


@diagnosis(
    "missing_coriolis",
    partial=HALF,
    hint="part of the acceleration is missing from {where}: a point moving along rotating "
    "axes has a Coriolis acceleration (2·ω × v_rel)",
)
def missing_coriolis(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The Coriolis part left out (a product of two rates, or a rate and Ω). When the
    student resolves along a rotating axis, the slip is looked for in all of the
    body's equations at once. `bead-rotating-hoop`, `N2 = 0`:

    > the Coriolis part of the acceleration is missing from the equations of bead:
    > -2*Omega*R*m*theta'*sin(Omega*t)*cos(theta) (the 2·ω × v_rel of a = a_O + α × r +
    > ω × (ω × r) + 2·ω × v_rel + a_rel)
    """
    term = f": {right(m)}" if m.correct is not None else ""
    return (
        f"the Coriolis part of the acceleration is missing from {where}{term} "
        "(the 2·ω × v_rel of a = a_O + α × r + ω × (ω × r) + 2·ω × v_rel + a_rel)"
    )


@diagnosis(
    "missing_gyroscopic",
    partial=HALF,
    hint="{where} lacks a term of Euler's equations: the gyroscopic term ω × (I_C·ω)",
)
def missing_gyroscopic(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """ω × (I_C·ω) left out of a 3D moment equation. `torque-free-axisymmetric`, `A*w1' = 0`:

    > the gyroscopic term ω × (I_C·ω) is missing from ΣM_C on body along its x axis: along
    > this axis it is -(A - C3)*(…)/4 (Euler's equations, ΣM_C = I_C·α + ω × (I_C·ω))

    About a fixed point, in Euler's form with I_O (`spinning-top`, `A0*w1' = m*g*l*…`):

    > the gyroscopic term ω × (I_O·ω) is missing from ΣM_O on top along its x axis: along
    > this axis it is … (Euler's equations about the fixed point O, ΣM_O = I_O·α + ω × (I_O·ω))

    Written with the wrong sign (`(A0 - C3)*w2*w3` for `(C3 - A0)*w2*w3`): "the gyroscopic
    term ω × (I_O·ω) has the wrong sign in ΣM_O on top along its x axis: …".
    """
    term = f": along this axis it is {right(m)}" if m.correct is not None else ""
    q = named(m.point) if m.detail.endswith("about the point") else "C"  # Euler's about Q
    slip = "has the wrong sign in" if m.detail.startswith("sign") else "is missing from"
    law = f"ΣM_{q} = I_{q}·α + ω × (I_{q}·ω)"
    euler = (
        f"Euler's equations about the fixed point {q}, {law}"
        if q != "C"
        else f"Euler's equations, {law}"
    )
    return f"the gyroscopic term ω × (I_{q}·ω) {slip} {where}{term} ({euler})"


RESTITUTION = "(v_B⁺ − v_A⁺)·n = −e·(v_B⁻ − v_A⁻)·n"


@diagnosis(
    "restitution",
    partial=HALF,
    hint="check {where}: the normal relative velocity after the impact is −e times the one before",
)
def restitution(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The restitution relation with the velocities before the impact of the wrong sign,
    without e, or with e on the velocities after it. `two-disks-colliding`,
    `u2 - u1 = e*(v2 - v1)`:

    > the velocities before the impact have the wrong sign in the restitution at P: the normal
    > relative velocity after it is −e times the one before, (v_B⁺ − v_A⁺)·n = −e·(v_B⁻ −
    > v_A⁻)·n

    One body's velocity with the wrong sign, `u2 - u1 = e*(v1 + v2)`: "the velocity of disk2
    before the impact has the wrong sign in the restitution at P (each body's velocity along
    the same normal n): …".
    """
    if m.detail == "e omitted":
        return (
            f"the coefficient of restitution e is missing from {where}: {RESTITUTION} "
            "(without e the impact would be perfectly elastic)"
        )
    if m.detail == "e inverted":
        return (
            f"e multiplies the velocities after the impact in {where}; it multiplies those "
            f"before: {RESTITUTION}"
        )
    if m.detail.startswith("sign of "):
        body = m.detail.removeprefix("sign of ")
        return (
            f"the velocity of {body} before the impact has the wrong sign in {where} (each "
            f"body's velocity along the same normal n): {RESTITUTION}"
        )
    return (
        f"the velocities before the impact have the wrong sign in {where}: the normal "
        f"relative velocity after it is −e times the one before, {RESTITUTION}"
    )


@diagnosis(
    "moment_of_inertia",
    partial=HALF,
    hint="check the moment of inertia of {body} about its centre of mass: the I_C·α term of "
    "{where} uses another value than the diagram's",
)
def moment_of_inertia(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The moment of inertia about the centre of mass recalled as another textbook value
    (a disk's m·R²/2 as a hoop's m·R², a rod's m·L²/12 as m·L²/3).
    `yo-yo`, `m*r^2*theta'' = T*r`:

    > the moment of inertia of yoyo about its centre of mass is m*r^2/2 (its inertia: in the
    > diagram), not m*r^2: the I_C·α term of ΣM_C on yoyo is m*r^2*theta''/2
    """
    assert m.inertia is not None  # (the diagram's, the one used)
    diagram, used = (show(simple(i)) for i in m.inertia)
    term = "I_C·Δω" if eq.impulsive else "I_C·α"  # over an impact: the jump in ω
    return (
        f"the moment of inertia of {eq.body} about its centre of mass is {diagram} (its "
        f"inertia: in the diagram), not {used}: the {term} term of {where} is {right(m)}"
    )


@diagnosis(
    "missing_inertia",
    hint="{body} has mass and accelerates: the inertia side of {where} is not 0",
)
def missing_inertia(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The inertia side written as zero (statics for a body with mass).
    `atwood-massive-pulley`, `r*T1 - r*T2 = 0`:

    > the inertia side of ΣM_O on pulley is missing: pulley has mass, so the sum is
    > M*r^2*theta''/2, not 0 (only a massless or non-accelerating body is in balance)
    """
    return (
        f"the inertia side of {where} is missing: {eq.body} has mass, so the sum is "
        f"{right(m)}, not 0 (only a massless or non-accelerating body is in balance)"
    )


@diagnosis(
    "moment_arm",
    partial=HALF,
    hint="check the lever arm of {subject}: its moment about {about} is r × F, with r from "
    "{about} to where the force acts",
)
def moment_arm(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A wrong lever arm: sin and cos swapped, one half of r × F only, or the force
    taken as if it acted at another point. `rod-pinned`,
    `-m*g*L/2*cos(theta) = m*L^2/3*theta''`:

    > sin and cos are swapped in the lever arm of weight of rod: its moment about O is
    > -L*g*m*sin(theta)/2, not -L*g*m*cos(theta)/2

    Or the arm's length times the whole force, |r|·|F| (a boom held by a 3-4-5 cable,
    ``4*T = 2*m*g + 4*P``):

    > the moment of cable about A is r × F, not |r|·|F|: only the part of the force at
    > right angles to r turns it (or the arm at right angles to the force): 12*T/5, not 4*T
    """
    if m.detail == "point":
        return (
            f"the moment of {m.subject} about {about(eq)} is taken as if it acted at "
            f"{m.point}: with its true point of application the moment is {right(m)}, "
            f"not {wrote(m)}"
        )
    if m.detail == "whole":
        return (
            f"the moment of {m.subject} about {about(eq)} is r × F, not |r|·|F|: only the part "
            f"of the force at right angles to r turns it (or the arm at right angles to the "
            f"force): {right(m)}, not {wrote(m)}"
        )
    if m.detail == "half":
        return (
            f"wrong lever arm for {m.subject}: its moment about {about(eq)} is r × F = "
            f"{right(m)} (both r_x·F_y and −r_y·F_x count), not {wrote(m)}"
        )
    return (
        f"sin and cos are swapped in the lever arm of {m.subject}: its moment about "
        f"{about(eq)} is {right(m)}, not {wrote(m)}"
    )


@diagnosis(
    "resultant_point",
    partial=HALF,
    hint="where does the resultant of {subject} act? At the centroid of the load's "
    "intensity: halfway along a uniform load, two thirds of the way towards the large end "
    "of a triangular one",
)
def resultant_point(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A distributed load's resultant placed at the wrong point: at the middle of the
    loaded length (right only for a uniform load) or at one of its ends. The resultant
    of a load of intensity q(s) along a segment acts at its centroid,
    s̄ = ∫ s·q ds / ∫ q ds: two thirds of the way towards the large end of a triangular
    load. `beam-linear-load`, `By*L = w0*L/2*(L/2)`:

    > the resultant of load acts at the centroid of the load, not at the middle of AB:
    > its moment about A is L^2*w0/3, not L^2*w0/4
    """
    return (
        f"the resultant of {m.subject} acts at the centroid of the load, not at "
        f"{m.point}: its moment about {about(eq)} is {right(m)}, not {wrote(m)}"
    )


@diagnosis(
    "component",
    partial=HALF,
    hint="check the component of {subject}: which angle is it measured from?",
)
def component(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """Sin and cos swapped in a force's component. `rolling-disk-icr`,
    `m*x'' = m*g*cos(beta) - F`:

    > sin and cos are swapped in the component of weight: it is g*m*sin(beta), not
    > g*m*cos(beta)

    Or a force's two components exchanged where they are numbers times its magnitude (a
    3-4-5 member along y, ``Ay + 3/5*F_AC = 0``):

    > the components of AC are exchanged: along this axis it is 4*F_AC/5, not 3*F_AC/5
    > (the other axis's)
    """
    if m.detail == "cosines":
        return (
            f"the components of {m.subject} are exchanged: along this axis it is {right(m)}, "
            f"not {wrote(m)} (the other axis's)"
        )
    return (
        f"sin and cos are swapped in the component of {m.subject}: it is {right(m)}, not {wrote(m)}"
    )


@diagnosis(
    "mass_for_weight",
    partial=HALF,
    hint="check the term of {subject}: a weight is m·g, and along an axis only its "
    "component counts",
)
def mass_for_weight(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """m where m·g belongs, or a force's magnitude used for its component.
    `rolling-disk-icr`, `N = m*cos(beta)`:

    > mass written where the weight belongs: weight gives -g*m*cos(beta), not -m*cos(beta)

    and `N = m*g`:

    > the magnitude of weight (g*m) is used where its component belongs: in ΣF_y on disk it
    > is -g*m*cos(beta)
    """
    if m.detail == "magnitude":
        return (
            f"the magnitude of {m.subject} ({wrote(m).removeprefix('-')}) is used where its "
            f"component belongs: in {where} it is {right(m)}"
        )
    return f"mass written where the weight belongs: {m.subject} gives {right(m)}, not {wrote(m)}"


@diagnosis(
    "external_impulse",
    partial=QUARTER,
    hint="check which impulses act from outside the bodies you add up: only without any "
    "is their linear momentum conserved",
)
def external_impulse(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """Over an impact, the linear momentum of several bodies taken as conserved while an
    impulse acts on them from outside (a pin, a support). `ballistic-pendulum`,
    `mb*v0 = mb*w*d + M*w*L/2`:

    > the impulse of pin on rod is left out of the bodies' momentum along x: it acts from
    > outside, so their linear momentum is not conserved through the impact; add its term
    > -Ox (it has no moment about O, where their angular momentum is conserved unless
    > another outside impulse acts)
    """
    return (
        f"the impulse of {m.subject} on {named(eq.body)} is left out of the bodies' momentum "
        f"along {eq.axis}: it acts from outside, so their linear momentum is not conserved "
        f"through the impact; add its term {right(m)} (it has no moment about "
        f"{named(m.point)}, where their angular momentum is conserved unless another outside "
        f"impulse acts)"
    )


@diagnosis(
    "weight_for_normal",
    partial=HALF,
    hint="check {subject}: it is made of the normal force, which the equations across the "
    "contact give — not always the weight",
)
def weight_for_normal(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The weight put for the normal force in a force made of it: kinetic friction μ·m·g
    for μ·N where the normal force is not the weight. `block-rough-incline`,
    `m*x'' = m*g*sin(beta) - mu*m*g`:

    > the weight of block is put for the normal force N in friction: it is -N*mu, not
    > -g*m*mu (the equations across the contact give N, and here it is not that weight)
    """
    return (
        f"the weight of {named(eq.body)} is put for the normal force {named(m.detail)} in "
        f"{m.subject}: it is {right(m)}, not {wrote(m)} (the equations across the contact "
        f"give {named(m.detail)}, and here it is not that weight)"
    )


@diagnosis(
    "wrong_point",
    hint="take every moment of {where}, the forces' and the inertia side, about one point "
    "({about}, as declared)",
)
def wrong_point(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """The forces' moments taken about one point and the inertia side about another
    (or about a point other than the declared one). A *correct* moment equation
    about any point is not a mistake: it is a `combination` of the reference.

    > the moments of the forces are taken about C, but this equation is about ICR (as
    > declared in moments:): take every moment about ICR
    """
    q = named(about(eq))
    if m.detail == "inertia":
        return (
            f"the forces' moments are about {q} but the inertia side is about {m.point}: "
            f"take both about the same point ({q}, as declared)"
        )
    return (
        f"the moments of the forces are taken about {m.point}, but this equation is about "
        f"{q} (as declared in moments:): take every moment about {q}"
    )


# Misreadings of the scene's motion (mechanics.misreadings): each edits every equation
# the misreading touches at once, so the student's own direction is covered too.


@diagnosis(
    "friction_direction",
    partial=HALF,
    hint="which way does the contact point slip? Kinetic friction opposes the slip of the "
    "contact point, not the motion of the centre",
)
def friction_direction(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """Kinetic friction drawn against the motion of the centre instead of against the slip of
    the contact point: its sense reversed in every equation it is in. Made where the problem
    states the motion (the rates of `initial:` or `instant:`) and the centre moves against
    the stated `slip:` there; the same edit of one equation is a `sign` slip too, listed
    after it. Without a stated motion, or with the centre moving along the slip, a reversed
    friction is a plain `sign`. A billiard ball with topspin
    (`tests/feedback/problems/billiard-topspin.yaml`), `m*x'' = -mu*N`:

    > friction is drawn against the motion of the centre, but kinetic friction opposes the
    > slip of the contact point, not the motion of the centre: here the contact point slips
    > against the centre's motion, so reverse friction in the equations of ball: its term is
    > N*mu, not -N*mu
    """
    term = f": its term is {right(m)}, not {wrote(m)}" if m.correct is not None else ""
    return (
        f"{m.subject} is drawn against the motion of the centre, but kinetic friction opposes "
        "the slip of the contact point, not the motion of the centre: here the contact point "
        f"slips against the centre's motion, so reverse {m.subject} in {where}{term}"
    )


@diagnosis(
    "moving_support",
    partial=QUARTER,
    hint="what {body} touches at {point} is free to move: is the acceleration of {body} only "
    "its motion relative to it?",
)
def moving_support(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A support that moves treated as fixed: a body in a rolling, pin or slider contact
    `between: [body, support]` whose equations leave out the acceleration of the support's
    material point at the contact (the body's acceleration taken relative to the support).
    A contact with a fixed surface (`body:`) never gives it. A block on a wedge free to slide
    (`tests/feedback/problems/wedge.yaml`), its equations written as on a fixed incline,
    `m*s'' = m*g*sin(beta)` and `N = m*g*cos(beta)`; the second:

    > wedge is taken as fixed in ΣF along [sin(beta), cos(beta)] on block, but wedge moves: the
    > contact at B fixes how block moves relative to wedge, so the acceleration of block is
    > that of wedge's point at B, [X'', 0], plus the acceleration relative to it (and, if wedge
    > turns, α × r + ω × (ω × r) + 2·ω × v_rel)
    """
    term = f"; in this equation {right(m)} is missing" if m.correct is not None else ""
    return (
        f"{m.subject} is taken as fixed in {where}, but {m.subject} moves: the contact at "
        f"{m.point} "
        f"fixes how {eq.body} moves relative to {m.subject}, so the acceleration of {eq.body} "
        f"is that of {m.subject}'s point at {m.point}, {m.detail}, plus the acceleration "
        f"relative to it (and, if {m.subject} turns, α × r + ω × (ω × r) + 2·ω × v_rel){term}"
    )


@diagnosis(
    "rotating_frame",
    partial=QUARTER,
    hint="a frame turns at a prescribed rate: are the inertia terms of {where} those of the "
    "inertial frame, or those seen from the turning frame?",
)
def rotating_frame(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A frame turned at a prescribed rate (an angle in time `t`, such as `Omega*t`) treated
    as still: the inertia terms of the acceleration seen from that frame, without the
    centrifugal (Ω²) and Coriolis (Ω·rate) parts of the turning, in all of the body's
    equations. An equation that lacks only one of those parts, and no other velocity part
    of its kind, is `missing_centripetal` or `missing_coriolis` too, listed first (they name
    the term); one that lacks both is this kind alone. A governor arm on a spinning shaft
    (`tests/feedback/problems/governor-arm.yaml`), `m*L^2/3*theta'' = -m*g*L/2*sin(theta)`:

    > the inertia terms of the equations of arm are those seen from S, as if S stood still,
    > but S turns at the prescribed rate Omega: in the inertial frame the acceleration has
    > the centrifugal and Coriolis parts of that turning, ω × (ω × r) and 2·ω × v_rel; in
    > this equation L^2*Omega^2*m*sin(2*theta)/6 is missing
    """
    term = f"; in this equation {right(m)} is missing" if m.correct is not None else ""
    return (
        f"the inertia terms of {where} are those seen from {m.subject}, as if {m.subject} "
        f"stood still, but {m.subject} turns at the prescribed rate {m.detail}: in the "
        "inertial frame the acceleration has the centrifugal and Coriolis parts of that "
        f"turning, ω × (ω × r) and 2·ω × v_rel{term}"
    )


@diagnosis(
    "linearized",
    partial=HALF,
    hint="this holds only for small angles: the problem asks for the full equation",
)
def linearized(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """A small-angle equation where the full one is asked: sin q ≈ q, cos q ≈ 1 and products
    of small quantities dropped, for a coordinate q inside a sine or cosine (or for all of
    them together). `rod-pinned`, `-m*g*L/2*theta = m*L^2/3*theta''`:

    > the equation is right only near theta = 0 (sin theta ≈ theta): the problem asks for the
    > full equation

    A problem that asks for the linearized equation (`linearize:`) accepts it.
    """
    q = named(m.subject.split(", ")[0])
    near = ", ".join(named(c) for c in m.detail.split(", "))
    return (
        f"the equation is right only near {near} = 0 (sin {q} ≈ {q}): the problem asks "
        "for the full equation"
    )


@diagnosis(
    "non_impulsive",
    partial=HALF,
    hint="over the instant of an impact, which forces give an impulse?",
)
def non_impulsive(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """Over an impact, a finite force — a body's weight — kept in an impulse–momentum
    equation: in an instant it gives no impulse, so only the impulsive forces of the
    contact (and the pins) appear. `rod-struck-at-end` with gravity,
    `m*vy = -m*g`:

    > weight of rod gives no impulse over the instant of the impact: leave -g*m out of
    > the impulse and momentum along y of rod (only the impulses count)
    """
    return (
        f"{m.subject} gives no impulse over the instant of the impact: leave {wrote(m)} out "
        f"of the {eq.label.split(': ', 1)[1]} of {eq.body} (only the impulses count)"
    )


@diagnosis(
    "wrong_equilibrium",
    partial=HALF,
    hint="which equilibrium is the motion about? Near it, what do sin and cos of the angle become?",
)
def wrong_equilibrium(m: Mistake, eq: ReferenceEquation, where: str) -> str:
    """In a `linearize:` problem, the equations linearized about the other equilibrium of
    an angle (q0 + π: the inverted position for the hanging one), the deviation still
    called q. `compound-pendulum-linearized`, `m*L^2/3*theta'' = m*g*L/2*theta`:

    > this is the equation linearized about theta = pi, not about theta = 0, the
    > equilibrium the problem asks for: expand sin(theta) and cos(theta) about theta = 0
    """
    q, asked = named(m.subject), m.point
    return (
        f"this is the equation linearized about {q} = {m.detail}, not about {q} = {asked}, "
        f"the equilibrium the problem asks for: expand sin({q}) and cos({q}) about "
        f"{q} = {asked}"
    )


declare(
    "dimension",
    """Terms of different dimensions, term by term, from the units in `given:` and
    `coordinates:` (unknown forces are newtons, N·m in couples).
    `rolling-disk-center`-like, `m*theta'' = m*g*R*sin(beta)`:

    > dimensions disagree: m*theta'' is kg/s² but R*g*m*sin(beta) is kg·m²/s² (N·m): terms of
    > one equation must have the same dimension

    and `N = m*g*cos(R)`:

    > dimensions disagree: the argument R of cos(R) is m; it must be dimensionless

    Units are products and quotients of `kg m s rad N J W Pa Hz` (and `1`) with
    integer powers: `m/s^2`, `kg*m^2`, `N*s/m`. An unknown unit is an input error
    at its line and column. A symbol without a unit is never guessed: terms with
    it are not dimension-checked.""",
    hint="the terms do not all have the same dimension: check the units term by term",
)
declare(
    "friction_not_impending",
    """In statics, `F = mu*N` written for a friction force that the diagram leaves below
    its maximum (an unknown of its own, not `friction:` at impending slip): static
    friction is at most μ_s·N. `block-on-incline`-like, `F = mu*N`:

    > slip is not impending here: F is at most mu*N (static friction |F| ≤ μ_s·N), not
    > equal to it; find F from equilibrium and compare it with mu*N""",
    partial=HALF,
    hint="is slip impending here? Static friction is at most μ_s·N",
)
declare(
    "rounding",
    """A decimal that would be right as a simple fraction: "matches if you meant 1/3
    for 0.3333333333, to 1e-10 — rounding? Write the exact value." Right for the given
    values counts too: `2*By = 600*1.3333333333` for a load w0 = 600 N/m on L = 2 m is
    "800 for 799.99999998" (the decimal is named as the product it makes). Where no simple
    fraction will do (a rounded cos 30°, `N = 2*9.81*0.866`), an equation that holds at the
    given values to within the problem's `tolerance`, at the diagram's solution, is told so:
    "exact values for its decimals (at the given values it is off by 3e-05 of its largest
    term)". The verdict stays `wrong`: decimals are exact as written.\"""",
    partial=Fraction(3, 4),
    hint="a rounded decimal stands where an exact value belongs: write it exactly",
)
declare(
    "energy",
    """An energy equation whose rate does not follow from the equations of motion,
    naming the forces that do work (friction, dampers): "… friction does work here,
    so T + V is not constant: include that work (work and energy, W_nc = ΔT + ΔV)".""",
    hint="as an energy equation it does not hold: which forces do work, and are T and V right?",
)
declare(
    "reference",
    """Always last for a wrong equation: the reference equation it was aimed at, as it
    should read. `rolling-disk-icr`, `m*x'' = m*g*sin(beta) + F`:

    > -F + g*m*sin(beta) = R*m*theta''

    (the text report prints it as `expected: …`).""",
)
declare(  # made by key.compare, from the findings of key.diagram
    "diagram",
    """With `--key`, on an equation that is right for the student's own diagram but
    wrong for the problem: what differs between the diagrams ("friction on disk at
    P is missing from your diagram (the key has [-F, 0])"). See below.""",
    hint="right for your diagram, but your diagram differs from the problem's",
)

# Findings of the diagram comparison only (key.diagram words them).
declare(
    "wrong_direction",
    equation=False,
    hint="{subject} points the wrong way in your diagram",
    diagram="weight on disk points the wrong way: the key has [g*m*sin(beta), -g*m*cos(beta)]",
)
declare(
    "wrong_components",
    equation=False,
    hint="{subject} has the wrong components in your diagram: check the angles",
    diagram="weight of block on block has the wrong components: the key has "
    "[g*m*sin(beta), -g*m*cos(beta)], your diagram [g*m*cos(beta), -g*m*sin(beta)]",
)
declare(
    "third_law",
    equation=False,
    hint="the forces two bodies exert on each other are equal and opposite (Newton's third "
    "law): check {subject}",
    diagram="pin (on cart) on cart: your diagram gives it Px, Py with the same sense as on "
    "the other body, but the forces two bodies exert on each other are equal and opposite "
    "(Newton's third law)",
)
declare(
    "wrong_point_of_application",
    equation=False,
    hint="{subject} acts at the wrong point in your diagram",
    diagram="normal on disk acts at the wrong point: at P in the key, at C in your diagram",
)
declare(
    "extra_couple",
    equation=False,
    hint="your diagram has a couple the problem does not have",
    diagram="the couple brake on wheel is not in the key",
    extra=True,
)
declare(
    "missing_body",
    equation=False,
    hint="your diagram lacks a body of the problem",
    diagram="the key has a body 'pulley' that your diagram lacks",
)
declare(
    "different_forces",
    equation=False,
    hint="the forces at a contact in your diagram do not match the problem's",
    diagram="the forces on disk at P (contact) do not match the key's (normal, friction) …",
)

KINDS = tuple(k.name for k in REGISTRY.values() if k.equation)
"""The kinds of an equation's diagnosis (the JSON ``diagnosis[].kind``)."""
