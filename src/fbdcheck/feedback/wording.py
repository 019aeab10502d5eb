"""What to tell a student about a mistake the verdict engine found (docs/feedback.md).

Every message says what to change, in the student's own symbols, and names the
concept with its place in the course notes.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy

from ..mechanics.mistakes import Mistake
from ..mechanics.newton_euler import ReferenceEquation
from ..verdicts import CheckTimeout, time_limit

KINDS = (
    "sign",
    "missing_force",
    "missing_couple",
    "extra_force",
    "parallel_axis",
    "missing_transport_term",
    "icr_misuse",
    "missing_centripetal",
    "missing_coriolis",
    "missing_gyroscopic",
    "missing_inertia",
    "moment_arm",
    "component",
    "mass_for_weight",
    "wrong_point",
    "dimension",
    "rounding",
    "energy",
    "diagram",
    "reference",
)


@dataclass
class Diagnosis:
    kind: str
    message: str
    subject: str = ""  # the force, couple or body concerned (for rubrics)


def show(expr: sympy.Expr) -> str:
    """An expression in the input syntax: ``3*R^2*m*theta''/2``."""
    return sympy.sstr(expr).replace("**", "^")


@functools.lru_cache(maxsize=8192)
def simple(expr: sympy.Expr) -> sympy.Expr:
    """A term as short as a brief trigsimp makes it (a student reads it); remembered, since a
    key's mistakes are described again for every submission graded against it."""
    try:
        with time_limit(0.5):
            return sympy.factor(sympy.trigsimp(sympy.expand(expr)))
    except (CheckTimeout, Exception):  # noqa: BLE001 - too slow, or sympy failing: as it is
        return expr


def rates_in(expr: sympy.Expr) -> list[str]:
    return sorted(str(s) for s in expr.free_symbols if str(s).endswith("'") and "''" not in str(s))


def sum_name(eq: ReferenceEquation) -> str:
    """``ΣF_x on disk``, ``ΣM_P on disk``, ``ΣM_O on top along its x axis``."""
    if eq.kind.startswith("force"):
        return f"ΣF_{eq.kind[-1]} on {eq.body}"
    along = f" along its {eq.kind[-1]} axis" if eq.kind != "moment" else ""
    return f"ΣM_{eq.point} on {eq.body}{along}"


def describe(m: Mistake, eq: ReferenceEquation) -> Diagnosis:
    """The diagnosis of one mistake of reference equation ``eq``, e.g. ``friction is missing
    from ΣF_x on disk: add its term -F``."""
    where = sum_name(eq) if not m.also else f"the equations of {eq.body}"
    about = eq.point or "C"
    right = show(simple(m.correct)) if m.correct is not None else ""
    wrote = show(simple(m.written)) if m.written is not None else ""
    what = f"the couple {m.subject}" if m.kind == "missing_couple" else m.subject
    text: str
    if m.kind == "sign":
        text = (
            f"{m.subject} has the wrong sign in {where}: flip the sign of its term "
            f"({right.removeprefix('-')}) relative to the other terms"
        )
    elif m.kind in ("missing_force", "missing_couple"):
        text = f"{what} is missing from {where}: add its term {right}"
        if m.kind == "missing_couple":
            text += " (a couple adds the same moment about every point, notes §2.1)"
    elif m.kind == "extra_force":
        text = (
            f"{m.subject} acts on {m.point}, not on {eq.body}: remove its term {wrote} from "
            f"{where} (each body's equations take only the forces on that body)"
        )
    elif m.kind == "mass_for_weight" and m.detail == "magnitude":
        text = (
            f"the magnitude of {m.subject} ({wrote.removeprefix('-')}) is used where its "
            "component belongs: "
            f"in {where} it is {right}"
        )
    elif m.kind == "mass_for_weight":
        text = f"mass written where the weight belongs: {m.subject} gives {right}, not {wrote}"
    elif m.kind == "component":
        text = (
            f"sin and cos are swapped in the component of {m.subject}: it is {right}, not {wrote}"
        )
    elif m.kind == "moment_arm" and m.detail == "point":
        text = (
            f"the moment of {m.subject} about {about} is taken as if it acted at {m.point}: with "
            f"its true point of application the moment is {right}, not {wrote}"
        )
    elif m.kind == "moment_arm" and m.detail == "half":
        text = (
            f"wrong lever arm for {m.subject}: its moment about {about} is r × F = {right} "
            f"(both r_x·F_y and −r_y·F_x count), not {wrote}"
        )
    elif m.kind == "moment_arm":
        text = (
            f"sin and cos are swapped in the lever arm of {m.subject}: its moment about {about} "
            f"is {right}, not {wrote}"
        )
    elif m.kind == "parallel_axis" and m.point and m.point != about:
        text = (
            f"the moment of inertia about {m.point} is used where the one about the centre of "
            f"mass belongs: remove {show(simple(m.written - m.correct))} "  # type: ignore[operator]
            "(parallel-axis theorem, I_P = I_C + m·d²; notes EQ 7)"
        )
    elif m.kind == "parallel_axis":
        text = (
            f"the moment of inertia about {about} is I_C + m·d² (parallel-axis theorem): the "
            f"m·d²·α term {right} is missing from {where}"
        )
    elif m.kind == "missing_transport_term" and m.detail == "eq8":
        text = (
            f"ΣM = I·α about {about} holds only about the centre of mass or a valid "
            f"instantaneous centre; about {about} the term {right} is missing — use "
            "ΣM_Q = I_C·α + m·r_QC × a_C (notes EQ 9, §2.3.3: moments about a point that is "
            "neither the centre of mass nor the instantaneous centre)"
        )
    elif m.kind == "missing_transport_term":
        text = (
            f"{about} is neither the centre of mass nor the instantaneous centre, so the "
            f"moment equation needs the term m·r_{about}C × a_C = {right} (notes EQ 9, §2.3.3: "
            "moments about a point that is neither the centre of mass nor the instantaneous "
            "centre)"
        )
    elif m.kind == "icr_misuse":
        rates = rates_in(m.correct) if m.correct is not None else []
        when = f" (here it does when {' = '.join(rates)} = 0)" if rates else ""
        text = (
            "ΣM_ICR = I_ICR·α (notes EQ 8) does not hold here: the contact point's acceleration "
            f"is not along the line to the centre of mass, so m·r_ICR,C × a_ICR = {right} is "
            "missing. EQ 8 holds only when that term vanishes — e.g. the centre of mass at the "
            f"geometric centre{when}; otherwise use EQ 9 or moments about C"
        )
    elif m.kind == "missing_centripetal":
        text = (
            f"the centripetal part of the acceleration is missing from {where}: {right} "
            "(a point on a rotating body accelerates towards the centre at r·ω²)"
        )
    elif m.kind == "missing_coriolis":
        text = (
            f"the Coriolis part of the acceleration is missing from {where}: {right} "
            "(2·ω × v_rel in the five-term acceleration, notes §1.0)"
        )
    elif m.kind == "missing_gyroscopic":
        text = (
            f"the gyroscopic term ω × (I_C·ω) is missing from {where}: along this axis it is "
            f"{right} (Euler's equations; notes EQ 4)"
        )
    elif m.kind == "missing_inertia":
        text = (
            f"the inertia side of {where} is missing: {eq.body} has mass, so the sum is "
            f"{right}, not 0 (only a massless or non-accelerating body is in balance)"
        )
    elif m.kind == "wrong_point" and m.detail == "inertia":
        text = (
            f"the forces' moments are about {about} but the inertia side is about {m.point}: "
            f"take both about the same point ({about}, as declared)"
        )
    elif m.kind == "wrong_point":
        text = (
            f"the moments of the forces are taken about {m.point}, but this equation is about "
            f"{about} (as declared in moments:): take every moment about {about}"
        )
    else:  # pragma: no cover - every kind the generator makes has a message above
        text = f"{m.kind} in {where}"
    return Diagnosis(m.kind, text)
