"""Candidate mistakes: each reference equation edited the way students get it wrong.

A wrong student equation is explained by a mistake when it lies in the span of
the reference system with the equation it aimed at replaced by the mistaken
one (the verdict engine decides that, exactly). Each :class:`Mistake` names
its kind — the JSON ``diagnosis[].kind`` of docs/feedback.md — the force or
term involved, and the correct and the mistaken term for the message.
``benchmarks/diagnoses.py`` makes every candidate of every shipped problem
into a student equation and checks that its kind comes back.

The candidates come in families, tried in the order of :data:`GENERATORS`. A
new kind is made here and registered, with its words, its documentation and
its default partial credit, in feedback.wording (the registry of kinds). The
families that misread the scene's motion as a whole — a moving support, the sense
of kinetic friction, a prescribed rotation, small angles — find their edits in
mechanics.misreadings and edit every equation the misreading touches at once.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import sympy

from ..expressions import as_expr, coordinate_symbol
from ..field import identically_zero
from ..scene import CENTER, ICR
from . import misreadings
from .kinematics import Reduction
from .model import Model
from .newton_euler import (
    APPLIED,
    BodyKinematics,
    EquationKind,
    ReferenceEquation,
    Term,
    body_kinematics,
    instantaneous_center,
)
from .symbols import TIME_SYMBOL
from .trig import pythagorean
from .vectors import cross, cross3, dot, sub

MAX_OTHER_POINTS = 8  # lever arms and moment points tried per equation


@dataclass
class Mistake:
    kind: str
    row: int  # the reference equation it edits
    residual: sympy.Expr  # the edited equation, lhs − rhs
    subject: str = ""  # the force, couple or body concerned
    correct: sympy.Expr | None = None  # the right term
    written: sympy.Expr | None = None  # the mistaken term (None: left out)
    point: str = ""  # another point involved (lever arm, moment point)
    detail: str = ""  # which variant of the kind (for the message)
    inertia: tuple[sympy.Expr, sympy.Expr] | None = None  # the diagram's I_C, the one used
    also: dict[int, sympy.Expr] = field(default_factory=dict)  # other rows edited alike
    together: tuple[Mistake, ...] = ()  # two slips: the single mistakes this one combines
    system: tuple[int, ...] = ()  # the edited row stands for its sum with these rows (the
    # bodies' momentum): the right equation is that sum, the slip what the edit changed in it


def residual_with(eq: ReferenceEquation, term: Term | None, new: sympy.Expr | None) -> sympy.Expr:
    """The equation with ``term`` replaced by ``new`` (dropped if None), or ``new`` added."""
    total = sympy.Integer(0)
    for t in eq.terms:
        expr = t.expr if t is not term else (new if new is not None else sympy.Integer(0))
        total += expr if t.role in APPLIED else -expr
    if term is None and new is not None:
        total += new
    return total


def swap_sin_cos(expr: sympy.Expr) -> sympy.Expr:
    """sin ↔ cos throughout (the classic component or lever-arm slip)."""
    swaps: dict[sympy.Expr, sympy.Expr] = {}
    for f in expr.atoms(sympy.sin, sympy.cos):
        other = sympy.cos if isinstance(f, sympy.sin) else sympy.sin
        swaps[f] = other(*f.args)
    return expr.xreplace(swaps)


def velocity_parts(
    expr: sympy.Expr, rates: set[sympy.Symbol], only: sympy.Symbol | None = None
) -> dict[str, sympy.Expr]:
    """The acceleration-free parts of an inertia term: centripetal (a rate squared, or a
    prescribed rotation's Ω²) and Coriolis (a product of two different rates, or rate × Ω).
    With ``only`` (a rate), the centripetal part is that rate's square's alone."""
    parts = {"missing_centripetal": sympy.Integer(0), "missing_coriolis": sympy.Integer(0)}
    for monomial in sympy.Add.make_args(sympy.expand(expr)):
        names = {str(s) for s in monomial.free_symbols}
        if any(n.endswith("''") for n in names):
            continue
        powers = [monomial.as_powers_dict().get(r, 0) for r in rates if r in monomial.free_symbols]
        degree = sum(powers)
        centripetal = degree in (0, 2) and len(powers) <= 1
        if centripetal and only is not None and only not in monomial.free_symbols:
            continue  # another rate's (or a prescribed rotation's) centripetal part
        parts["missing_centripetal" if centripetal else "missing_coriolis"] += monomial
    return parts


def gravity_symbols(model: Model) -> set[sympy.Symbol]:
    """Given symbols that are an acceleration of gravity (named g, or in m/s^2)."""
    out = set()
    for name, symbol in model.given.items():
        unit = model.scene.given[name].unit
        text = unit.text.replace(" ", "").replace("**", "^") if unit is not None else ""
        if name == "g" or text == "m/s^2":
            out.add(symbol)
    return out


@dataclass
class Editing:
    """One reference equation being edited: what the candidate generators share."""

    model: Model
    red: Reduction
    reference: list[ReferenceEquation]
    row: int
    is_zero: Callable[[sympy.Expr], bool]
    eq: ReferenceEquation = field(init=False)
    rates: set[sympy.Symbol] = field(init=False)  # first derivatives and generalized speeds
    gravity: set[sympy.Symbol] = field(init=False)
    moment: bool = field(init=False)
    axis: int | None = field(init=False)  # a force equation's axis

    def __post_init__(self) -> None:
        self.eq = eq = self.reference[self.row]
        model = self.model
        self.rates = {coordinate_symbol(q, 1) for q in model.coordinates} | set(model.speeds)
        self.gravity = gravity_symbols(model)
        self.moment = eq.kind.is_moment
        self.axis = eq.kind.axis_index if eq.kind.is_force else None

    def edit(self, kind: str, term: Term | None, new: sympy.Expr | None, **details: Any) -> Mistake:
        """The equation with ``term`` replaced by ``new`` (see :func:`residual_with`)."""
        return Mistake(kind, self.row, residual_with(self.eq, term, new), **details)

    def misread(self, kind: str, t: Term, written: sympy.Expr, **details: Any) -> Mistake:
        """A force's or couple's term written wrongly."""
        return self.edit(
            kind, t, written, subject=t.name, correct=t.expr, written=written, **details
        )


def applied_terms(ed: Editing) -> Iterator[Mistake]:
    """Each force and couple: its sign, left out, and a force's slips of g, sin/cos,
    magnitude and lever arm."""
    eq, moment = ed.eq, ed.moment
    for t in eq.terms:
        if t.role not in APPLIED:
            continue
        yield ed.misread("sign", t, -t.expr)
        missing = "missing_force" if t.role == "force" else "missing_couple"
        yield ed.edit(missing, t, None, subject=t.name, correct=t.expr)
        if t.force is None:
            continue
        if t.force.kind == "spring":
            yield from damper_parts(ed, t)
        for g in ed.gravity & t.expr.free_symbols:
            yield ed.misread("mass_for_weight", t, t.expr.xreplace({g: 1}))
        swapped = swap_sin_cos(t.expr)
        if swapped != t.expr:
            yield ed.misread("moment_arm" if moment else "component", t, swapped)
        if ed.axis is not None and len(t.force.vector) == 2:
            yield from swapped_cosines(ed, t)
        if ed.axis is not None:
            size = magnitude([ed.red.reduce(c) for c in t.force.vector])
            if size is not None:
                yield ed.misread("mass_for_weight", t, size, detail="magnitude")
                yield ed.misread("mass_for_weight", t, -size, detail="magnitude")
        if moment and eq.origin is not None:
            yield from lever_arms(ed.model, ed.red, eq, t, ed.misread)
        yield from weight_for_normal(ed, t)


def weight_for_normal(ed: Editing, t: Term) -> Iterator[Mistake]:
    """A force made of another force's unknown — friction μ·N of the normal force N, whose
    length is N — with the body's weight put for that unknown: ``mu*m*g`` for ``mu*N`` on an
    incline, or wherever something else pushes across the contact (``detail``: the unknown)."""
    force = t.force
    assert force is not None
    vector = [ed.red.reduce(c) for c in force.vector]
    mine = set(ed.model.unknowns) & set().union(*(as_expr(c).free_symbols for c in vector))
    others = [f for f in ed.model.forces if f.body == force.body and f is not force]
    owners = {  # the other forces an unknown of this one is the length of
        u: f
        for u in mine
        for f in others
        if any(u in as_expr(c).free_symbols for c in f.vector)
        and length_of(tuple(ed.red.reduce(c) for c in f.vector)) == u
    }
    if not owners or length_of(tuple(vector)) in owners:
        return
    mass = ed.model.bodies[force.body].mass
    weights = {mass * g for g in ed.gravity}  # the body's weight, as drawn: m·g
    lengths = (length_of(tuple(ed.red.reduce(c) for c in f.vector)) for f in others)
    size = next((w for w in lengths if w in weights), None)
    if size is None:
        return
    for u in sorted(owners.keys() & t.expr.free_symbols, key=str):
        yield ed.misread("weight_for_normal", t, t.expr.xreplace({u: size}), detail=str(u))


def swapped_cosines(ed: Editing, t: Term) -> Iterator[Mistake]:
    """A planar force's components exchanged where they are numbers times one magnitude:
    ``3/5*F_AC`` along y for a 3-4-5 member whose y-component is ``4/5*F_AC`` (with sines
    and cosines, :func:`swap_sin_cos` reads it)."""
    assert t.force is not None and ed.axis is not None
    here = t.expr
    other = ed.red.reduce(t.force.vector[1 - ed.axis])
    if here == 0 or other == 0:
        return
    ratio = sympy.cancel(other / here)
    if not ratio.is_number or ratio in (1, -1):
        return
    for written in (other, -other):
        yield ed.misread("component", t, written, detail="cosines")


MAX_SPRING_TERMS = 40  # a damped spring's term expanded: beyond this, not split in two


def damper_parts(ed: Editing, t: Term) -> Iterator[Mistake]:
    """A damped spring's term has two parts, the elastic k·(ℓ − ℓ0) and the damping c·ℓ'
    (the terms in a rate): each with the wrong sign by itself, and the damping left out.
    Not where the spring moves in time by itself (an anchor driven at v0: ℓ' = x' − v0 has
    a part without a rate)."""
    if TIME_SYMBOL in t.expr.free_symbols:
        return
    terms = sympy.Add.make_args(sympy.expand(t.expr))
    if len(terms) > MAX_SPRING_TERMS:
        return
    damping = sympy.Add(*(a for a in terms if a.free_symbols & ed.rates))
    elastic = sympy.Add(*(a for a in terms if not a.free_symbols & ed.rates))
    if damping == 0 or elastic == 0:
        return
    for part, rest, what in ((damping, elastic, "damping"), (elastic, damping, "elastic force")):
        subject = f"the {what} of {t.name}"
        yield ed.edit("sign", t, rest - part, subject=subject, correct=part, written=-part)
    subject = f"the damping of {t.name}"
    yield ed.edit("missing_force", t, elastic, subject=subject, correct=damping)


def moment_points(ed: Editing) -> Iterator[Mistake]:
    """A planar moment equation about the wrong point (see :func:`moment_point_mistakes`)."""
    if ed.moment and ed.eq.origin is not None:
        yield from moment_point_mistakes(ed.model, ed.red, ed.eq, ed.row, ed.is_zero, ed.edit)


def inertia_side(ed: Editing) -> Iterator[Mistake]:
    """The inertia side: written as zero, without its velocity parts or gyroscopic term, and
    in 3D without the transport term about a point Q ≠ C."""
    eq, model, rates = ed.eq, ed.model, ed.rates
    dynamic = set(model.unknowns) | {s for s in eq.residual.free_symbols if str(s).endswith("'")}
    dynamic -= rates
    for t in eq.terms:
        statics = residual_with(eq, t, None)
        parts = {}
        if t.role in ("inertia", "transport") and model.impact is None:  # no rates: jumps
            parts = {kind: part for kind, part in velocity_parts(t.expr, rates).items() if part}
        whole = [kind for kind, part in parts.items() if ed.is_zero(t.expr - part)]
        if t.role == "transport" and ed.moment and eq.origin is None:  # 3D: about Q ≠ C
            yield transport_left_out(ed, t)  # before its Coriolis part: I_C about Q, likelier
        for kind in whole:  # the whole inertia term is this part: named first (Coriolis)
            yield ed.edit(kind, t, t.expr - parts[kind], subject=eq.body, correct=parts[kind])
        if t.role == "inertia" and t.expr != 0 and statics.free_symbols & dynamic:
            yield ed.edit("missing_inertia", t, None, subject=eq.body, correct=t.expr)
        for kind, part in parts.items():
            if kind not in whole:
                yield ed.edit(kind, t, t.expr - part, subject=eq.body, correct=part)
        if t.role == "inertia" and model.impact is not None:
            yield from momentum_before_flipped(ed, t)
        if t.role == "gyroscopic" and t.expr != 0:
            yield ed.edit("missing_gyroscopic", t, None, subject=eq.body, correct=t.expr)
            yield ed.edit(
                "missing_gyroscopic",
                t,
                -t.expr,
                subject=eq.body,
                correct=t.expr,
                written=-t.expr,  # what scales it to the student's side: a change of 2·term
                detail="sign",
            )


def transport_left_out(ed: Editing, transport: Term) -> Mistake:
    """Euler's equations about a point Q ≠ C without the transport term m·r_QC × a_C: about
    a fixed point, I_C used where I_Q belongs (the parallel-axis part of I_Q, named in the
    student's speeds where Q is a point of the body), else the transport term missing."""
    eq = ed.eq
    if not _stands_still(ed, eq.point):
        return ed.edit(
            "missing_transport_term",
            transport,
            None,
            subject=eq.body,
            correct=transport.expr,
            point=eq.point or "",
        )
    written = _parallel_part_as_written(ed, transport)
    return ed.edit(
        "parallel_axis",
        transport,
        None,
        subject=eq.body,
        correct=transport.expr if written is None else written,
        point=eq.point or "",
        detail="" if written is None else "euler",
    )


def _parallel_part_as_written(ed: Editing, transport: Term) -> sympy.Expr | None:
    """The transport term about a fixed point Q of the body as the parallel-axis part of
    Euler's equations, I_par·α + ω × (I_par·ω) with I_par = m·(|r|²·1 − r·rᵀ), along the
    axis in the student's speeds (a rod hinged at O: ``L^2*m*w1'/4 - L^2*m*w2*w3/4``);
    None where Q is no point of the body or the two forms differ."""
    eq, model, red = ed.eq, ed.model, ed.red
    axis = eq.kind.axis_index
    arm = _arm_in_body(ed)
    if arm is None or axis is None:
        return None
    kin = body_kinematics(model, red, eq.body)
    assert kin.body_omega is not None  # _arm_in_body: a rigid body with its frame
    speeds = {e: s for s, e in model.speeds.items() if not str(s).endswith("'")}
    omega = [speeds.get(c, c) for c in kin.body_omega]
    alpha = [
        coordinate_symbol(str(speeds[c]), 1) if c in speeds else red.derivative(c)
        for c in kin.body_omega
    ]
    part = parallel_inertia(model.bodies[eq.body].mass, arm)
    spun = part * sympy.Matrix(omega)
    written = sympy.expand(
        (part * sympy.Matrix(alpha))[axis] + cross3(tuple(omega), tuple(spun))[axis]
    )
    if not ed.is_zero(red.reduce(written.xreplace(model.speeds)) - transport.expr):
        return None
    return written


def _arm_in_body(ed: Editing) -> sympy.Matrix | None:
    """r_QC in the body's frame, Q the moment point, if it is constant there (Q a point of
    the body) and the body rotates with a frame and an inertia tensor; else None."""
    eq, model, red = ed.eq, ed.model, ed.red
    body = model.bodies[eq.body]
    if eq.point in (None, CENTER) or eq.point not in model.points:
        return None
    if body.rotation is None or body.inertia_tensor is None:
        return None
    kin = body_kinematics(model, red, eq.body)
    if kin.body_omega is None:
        return None
    to_body = body.rotation.applyfunc(red.reduce).T
    r = to_body * sympy.Matrix(sub(kin.position, model.points[eq.point]))
    if not all(ed.is_zero(red.derivative(c)) for c in r):
        return None  # Q is not a point of the body: I_Q is not constant in its frame
    anywhere = {s: sympy.Integer(0) for s in (*_positions(model), TIME_SYMBOL)}
    return r.xreplace(anywhere)  # constant (in time, so in the frames' own rates): anywhere


def momentum_before_flipped(ed: Editing, inertia: Term) -> Iterator[Mistake]:
    """An impulse equation along an axis with the body's momentum before the impact of the
    wrong sign (its velocity taken the other way): m·(v⁺ + v⁻) for m·(v⁺ − v⁻)."""
    eq, model = ed.eq, ed.model
    motion = (model.impact or {}).get(eq.body)
    if motion is None or ed.axis is None:
        return
    before = ed.red.reduce(model.bodies[eq.body].mass * motion.velocity_before[ed.axis])
    if ed.is_zero(before):
        return  # at rest along this axis before: no sign to slip
    yield ed.edit(
        "sign",
        inertia,
        inertia.expr + 2 * before,
        subject=f"the momentum of {eq.body} before the impact",
        correct=-before,
        written=before,
    )


def gyroscopic_about_point(ed: Editing) -> Iterator[Mistake]:
    """Euler's equations about a fixed point Q without their gyroscopic term ω × (I_Q·ω),
    I_Q = I_C + m·(|r|²·1 − r·rᵀ) (r = r_QC): the top's ``A0*w1' = m*g*l*…`` about its tip.
    The reference holds ω × (I_C·ω) in its gyroscopic term and the rest of ω × (I_Q·ω) in
    its transport term m·r_QC × a_C (Q fixed); the mistake takes both out, so the
    gyroscopic term becomes −ω × (I_par·ω)."""
    eq, model, red = ed.eq, ed.model, ed.red
    body = model.bodies[eq.body]
    axis = eq.kind.axis_index
    gyroscopic = next((t for t in eq.terms if t.role == "gyroscopic"), None)
    if axis is None or gyroscopic is None or not ed.moment:
        return
    if not _stands_still(ed, eq.point):
        return  # Q moves: Euler's equations about it do not hold
    arm = _arm_in_body(ed)
    if arm is None or body.inertia_tensor is None:
        return
    kin = body_kinematics(model, red, eq.body)
    w = sympy.Matrix(kin.body_omega)
    rest = red.reduce(cross3(tuple(w), tuple(parallel_inertia(body.mass, arm) * w))[axis])
    if ed.is_zero(rest):
        return  # ω × (I_par·ω) vanishes along this axis: the plain slip says it
    about = body.inertia_tensor + parallel_inertia(body.mass, arm)
    written = _gyroscopic_as_written(model, about, w, axis)
    for detail, new, wrote in (
        ("about the point", -rest, None),
        ("sign about the point", -gyroscopic.expr - 2 * rest, -written),
    ):
        yield ed.edit(
            "missing_gyroscopic",
            gyroscopic,
            new,
            subject=eq.body,
            correct=written,
            written=wrote,
            point=eq.point,
            detail=detail,
        )


def _stands_still(ed: Editing, point: str | None) -> bool:
    """Whether a point of the scene is fixed: its position holds no coordinate or rate."""
    moving = ed.rates | _positions(ed.model)
    position = ed.model.points.get(point, ()) if point is not None else ()
    return all(ed.red.reduce(c).free_symbols.isdisjoint(moving) for c in position)


def parallel_inertia(mass: sympy.Expr, r: sympy.Matrix) -> sympy.Matrix:
    """m·(|r|²·1 − r·rᵀ): what the parallel-axis theorem adds to I_C about a point at −r."""
    return mass * ((r.T * r)[0] * sympy.eye(3) - r * r.T)


def _gyroscopic_as_written(
    model: Model, about: sympy.Matrix, w: sympy.Matrix, axis: int
) -> sympy.Expr:
    """ω × (I_Q·ω) along an axis as the student writes it: in their generalized speeds
    where ω's components are theirs (the top's ``-A0*w2*w3 + C3*w2*w3``), else in the
    rates of the coordinates."""
    speeds = {e: s for s, e in model.speeds.items() if not str(s).endswith("'")}
    omega = sympy.Matrix([speeds.get(c, c) for c in w])
    return sympy.expand(cross3(tuple(omega), tuple(about * omega))[axis])


TEXTBOOK_INERTIAS = tuple(
    sympy.Rational(c) for c in ("1", "1/2", "1/3", "1/4", "1/12", "2/5", "2/3", "3/2", "7/5")
)
"""The coefficients c of I = c·m·d² that students recall: a hoop, a disk, a rod about its
end, a disk about a diameter, a rod about its centre, a sphere solid and hollow, a disk and
a sphere about a point of their rim."""


def inertia_value(ed: Editing) -> Iterator[Mistake]:
    """A planar rigid body's I_C written as another textbook value (a disk's m·R²/2 as
    m·R², a rod's m·L²/12 as m·L²/3): the I_C·α term scaled, anything about a point
    Q ≠ C (the m·r_QC × a_C term) kept as it is."""
    body = ed.model.bodies[ed.eq.body]
    if not ed.moment or ed.eq.origin is None or body.inertia is None:
        return
    coefficient, rest = as_expr(body.inertia).as_coeff_Mul()
    if not coefficient.is_Rational or coefficient <= 0 or rest.is_Symbol or rest == 1:
        return  # a number, or a symbol (I): nothing the student recalls wrongly
    term = next((t for t in ed.eq.terms if t.role == "inertia" and t.expr != 0), None)
    if term is None:
        return
    for recalled in TEXTBOOK_INERTIAS:
        if recalled != coefficient:
            yield ed.edit(
                "moment_of_inertia",
                term,
                recalled / coefficient * term.expr,
                subject=ed.eq.body,
                correct=term.expr,
                written=recalled / coefficient * term.expr,
                inertia=(body.inertia, recalled * rest),
            )


def other_bodies(ed: Editing) -> Iterator[Mistake]:
    """A force on another body in this body's sum (see :func:`extra_forces`)."""
    yield from extra_forces(ed.model, ed.red, ed.eq, ed.axis, ed.edit)


def whole_body(ed: Editing) -> Iterator[Mistake]:
    """A velocity term left out of all the body's equations (see :func:`body_wide`); over
    an impact there are no rates, only jumps in velocity."""
    if ed.model.impact is None:
        yield from body_wide(ed.model, ed.reference, ed.row, ed.rates)


def misreading(ed: Editing, kind: str) -> Iterator[Mistake]:
    """The misreadings of kind ``kind`` that concern this equation, each a mistake that edits
    every equation the misreading changes (``also``: the others). An equation it leaves as it
    is gets one too, when others change: a student's combination may be aimed at it."""
    for m in misreadings.of_scene(ed.model, ed.red, ed.reference)[kind]:
        also = {i: e for i, e in m.edits.items() if i != ed.row}
        if ed.row not in m.rows or not (also or ed.row in m.edits):
            continue
        edited = m.edits.get(ed.row, ed.eq.residual)
        change = sympy.expand(edited - ed.eq.residual)  # the inertia part dropped, or 2·−F
        details: dict[str, Any] = {"correct": change if change != 0 else None}
        if kind == "friction_direction" and change != 0:  # its term, and its sense as written
            details = {"correct": -change / 2, "written": change / 2}
        elif kind == "linearized":
            details = {}
        yield Mistake(
            kind,
            ed.row,
            edited,
            subject=m.subject,
            point=m.point,
            detail=m.detail,
            also=also,
            **details,
        )


def friction_sense(ed: Editing) -> Iterator[Mistake]:
    """Kinetic friction against the motion of the centre, not the slip (before ``sign``: the
    same edit of one equation, named by its cause)."""
    yield from misreading(ed, "friction_direction")


def moving_support(ed: Editing) -> Iterator[Mistake]:
    """The body's equations as if the body it is in contact with were fixed."""
    yield from misreading(ed, "moving_support")


def rotating_frame(ed: Editing) -> Iterator[Mistake]:
    """The equations as if a frame turned at a prescribed rate were still (after the missing
    centripetal and Coriolis parts: where one of them is all that changes, it names it)."""
    yield from misreading(ed, "rotating_frame")


def non_impulsive(ed: Editing) -> Iterator[Mistake]:
    """Over an impact, a body's weight kept in its impulse–momentum equations (a finite
    force gives no impulse in an instant)."""
    model, eq = ed.model, ed.eq
    if model.impact is None or eq.body not in model.bodies:
        return
    body = model.bodies[eq.body]
    finite = [(f.name, f.vector, f.at) for f in model.finite_forces if f.body == eq.body]
    if model.gravity is not None:
        weight = tuple(body.mass * c for c in model.gravity)
        finite.append((f"weight of {eq.body}", weight, body.center))
    for name, vector, at in finite:
        if ed.axis is not None:
            kept = vector[ed.axis]
        elif ed.moment and eq.origin is not None:
            kept = cross(sub(model.points[at], eq.origin), vector)
        else:
            continue
        if kept != 0:
            yield ed.edit("non_impulsive", None, kept, subject=name, written=kept)


RESTITUTION_SLIPS = ("sign", "e omitted", "e inverted")  # the variants of `restitution`


def external_impulse(ed: Editing) -> Iterator[Mistake]:
    """Over an impact, the bodies' linear momentum taken as conserved with an outside impulse
    acting: a pendulum's pin impulse left out of the bullet and rod's momentum. For each
    outside impulse in a body's row, that row without it plus another body's row along the
    same axis — the two bodies' momentum, which the student wrote (``system``: the right
    equation is the sum; the body's own row alone has ``missing_force``). ``point`` is where
    the impulse acts, about which it has no moment."""
    eq = ed.eq
    if not eq.impulsive or ed.axis is None:
        return
    between = {id(f.source) for f in ed.model.forces if f.kind == "reaction"}  # both sides
    outside = [
        t
        for t in eq.terms
        if t.role == "force" and t.force is not None and id(t.force.source) not in between
    ]
    for j, other in enumerate(ed.reference):
        if other.body == eq.body or other.kind != eq.kind or not other.impulsive:
            continue
        for t in outside:
            assert t.force is not None
            yield Mistake(
                "external_impulse",
                ed.row,
                residual_with(eq, t, None) + other.residual,
                subject=t.name,
                correct=t.expr,
                point=t.force.at,
                system=(j,),
            )


def restitution_slips(ed: Editing) -> Iterator[Mistake]:
    """The restitution relation (v⁺·n = −e·v⁻·n, relative normal velocities at the contact)
    with the velocities before the impact of the wrong sign, without e (a perfectly
    elastic impact), or with e on the velocities after it."""
    if ed.eq.kind is not EquationKind.RESTITUTION:
        return
    approach = next(t for t in ed.eq.terms if t.role == "approach")
    e = next(r.e for r in ed.model.restitution if r.name == approach.name)
    if e == 0:
        return
    edits = (-approach.expr, approach.expr / e, approach.expr / e**2)
    for detail, new in zip(RESTITUTION_SLIPS, edits, strict=True):
        if detail == "sign" or e != 1:  # with e = 1, leaving e out or moving it is no slip
            yield ed.edit("restitution", approach, new, subject=approach.name, detail=detail)
    yield from one_velocity_flipped(ed, approach, e)


def one_velocity_flipped(ed: Editing, approach: Term, e: sympy.Expr) -> Iterator[Mistake]:
    """The restitution relation with one body's velocity before the impact of the wrong
    sign (its direction taken the other way): e·(v_B⁻ + v_A⁻)·n for e·(v_B⁻ − v_A⁻)·n."""
    from .impulse import point_velocity  # an impact's parts: loaded only for one

    model = ed.model
    if model.impact is None:
        return
    r = next(r for r in model.restitution if r.name == approach.name)
    at = model.points[r.at]
    for body, sign in ((r.second, 1), (r.first, -1)):
        if body is None or body not in model.impact:
            continue
        centre = model.points[model.bodies[body].center]
        before = dot(point_velocity(model.impact[body], centre, at, False), r.normal)
        if ed.is_zero(before) or ed.is_zero(approach.expr - sign * e * before):
            continue  # at rest before, or the only velocity: the whole sign says it
        yield ed.edit(
            "restitution",
            approach,
            approach.expr - 2 * sign * e * before,
            subject=approach.name,
            detail=f"sign of {body}",
        )


def wrong_equilibrium(ed: Editing) -> Iterator[Mistake]:
    """A ``linearize:`` problem's equations linearized about the other equilibrium."""
    yield from misreading(ed, "wrong_equilibrium")


def small_angles(ed: Editing) -> Iterator[Mistake]:
    """The equations linearized for small values of a coordinate."""
    yield from misreading(ed, "linearized")


GENERATORS: tuple[Callable[[Editing], Iterator[Mistake]], ...] = (
    non_impulsive,
    restitution_slips,
    external_impulse,
    wrong_equilibrium,
    friction_sense,
    applied_terms,
    moment_points,
    inertia_side,
    inertia_value,
    other_bodies,
    whole_body,
    moving_support,
    rotating_frame,
    gyroscopic_about_point,
    small_angles,
)
"""The families of candidate mistakes, in the order they are tried (most common first).
Where two make the same edit, the order is the order of the diagnoses: the other
equilibrium of a linearization before the sign of the weight it flips; a reversed kinetic
friction before the plain sign slip (it names the cause); a missing centripetal or
Coriolis part before the rotating frame (it names the one part that is missing); the
rotating frame before Euler's gyroscopic term about a point (a governor arm's
centrifugal moment is both: the shaft's turning left out names the cause)."""


def candidate_mistakes(
    model: Model,
    red: Reduction,
    reference: list[ReferenceEquation],
    row: int,
    is_zero: Callable[[sympy.Expr], bool] = lambda e: sympy.expand(e) == 0,
) -> Iterator[Mistake]:
    """The mistakes of one reference equation, most common first.

    ``is_zero`` decides identities (the verdict engine's exact test is passed in)
    — it tells a parallel-axis slip from a missing transport term.
    """
    editing = Editing(model, red, reference, row, is_zero)
    for generate in GENERATORS:
        yield from generate(editing)


def body_wide(
    model: Model, reference: list[ReferenceEquation], row: int, rates: set[sympy.Symbol]
) -> Iterator[Mistake]:
    """A velocity term left out of the body's acceleration everywhere — in every component
    (a student resolving along a rotating axis combines several inertial ones): all its
    centripetal, Coriolis or gyroscopic parts, or the centripetal part of one rate of two or
    more (``detail``: that rate; a spherical pendulum's radial equation without φ'²)."""
    body = reference[row].body
    rows = [i for i, r in enumerate(reference) if r.body == body]

    parts: dict[tuple[sympy.Expr, sympy.Symbol | None], dict[str, sympy.Expr]] = {}

    def velocity(kind: str, only: sympy.Symbol | None = None) -> Callable[[Term], sympy.Expr]:
        def part(t: Term) -> sympy.Expr:
            if t.role not in ("inertia", "transport"):
                return sympy.Integer(0)
            if (t.expr, only) not in parts:  # each term expanded once per rate, not per kind
                parts[t.expr, only] = velocity_parts(t.expr, rates, only)
            return parts[t.expr, only][kind]

        return part

    def gyroscopic(t: Term) -> sympy.Expr:
        return t.expr if t.role == "gyroscopic" else sympy.Integer(0)

    made: set[frozenset] = set()  # one rate's part may be all of them: said once

    def alike(edits: dict[int, sympy.Expr]) -> bool:
        """Whether an edit of other rows may be made for ``row``, which it leaves as it is: a
        student's combination of the body's force equations may aim at any of them, and a
        moment equation about another point combines the force equations too — but a force
        equation is no combination of moment equations (their edit changes the solution
        elsewhere, which explains nothing about it)."""
        return not reference[row].kind.is_force or all(reference[i].kind.is_force for i in edits)

    def left_out(kind: str, part_of: Callable[[Term], sympy.Expr], detail: str = ""):
        edits, dropped = _dropped_everywhere(reference, rows, row, part_of)
        edit = frozenset(edits.items())
        if len(edits) >= 2 and edit not in made and (row in edits or alike(edits)):
            made.add(edit)
            also = {i: e for i, e in edits.items() if i != row}
            residual = edits.get(row, reference[row].residual)
            correct = dropped if dropped != 0 else None
            yield Mistake(
                kind, row, residual, subject=body, correct=correct, also=also, detail=detail
            )

    for kind in ("missing_centripetal", "missing_coriolis", "missing_gyroscopic"):
        yield from left_out(kind, gyroscopic if kind == "missing_gyroscopic" else velocity(kind))
    spinning = sorted(
        (r for r in rates if any(r in reference[i].residual.free_symbols for i in rows)), key=str
    )
    for rate in spinning if len(spinning) > 1 else []:
        yield from left_out("missing_centripetal", velocity("missing_centripetal", rate), str(rate))


def _dropped_everywhere(
    reference: list[ReferenceEquation],
    rows: list[int],
    row: int,
    part_of: Callable[[Term], sympy.Expr],
) -> tuple[dict[int, sympy.Expr], sympy.Expr]:
    """The rows with each term's ``part_of`` left out (those it changes), and what is left
    out of row ``row``."""
    edits: dict[int, sympy.Expr] = {}
    dropped = sympy.Integer(0)
    for i in rows:
        eq = reference[i]
        left_out = [part_of(t) for t in eq.terms]
        total = sympy.Add(eq.residual, *left_out)  # inertia-side terms: residual = lhs − rhs
        if i == row:
            dropped = sympy.Add(*left_out)
        if total != eq.residual:
            edits[i] = total
    return edits, dropped


def magnitude(components: list[sympy.Expr]) -> sympy.Expr | None:
    """|F| of a force with two or more non-zero components, if it simplifies (m*g, not a root
    of squares); an unknown magnitude N is |N| = N, as drawn (the exact test has no abs)."""
    if sum(c != 0 for c in components) < 2:
        return None
    size = _length(components)
    if size is None or (isinstance(size, sympy.Pow) and size.exp == sympy.Rational(1, 2)):
        return None
    return size


def distance(r: list[sympy.Expr]) -> sympy.Expr | None:
    """|r| of a lever arm, if it simplifies (``4``, ``5``, ``L``, ``sqrt(13)``; not a root
    of squares of symbols); None for a zero arm."""
    if all(c == 0 for c in r):
        return None
    size = _length(r)
    if size is None or any(
        isinstance(p, sympy.Pow) and p.exp == sympy.Rational(1, 2) and not p.base.is_number
        for p in sympy.preorder_traversal(size)
    ):
        return None
    return size


@functools.lru_cache(maxsize=1024)
def length_of(components: tuple[sympy.Expr, ...]) -> sympy.Expr | None:
    """:func:`_length`, remembered: a force's length is asked for each term of each equation
    (a body with 24 forces took the mistake search past its limit)."""
    return _length(list(components))


def _length(components: list[sympy.Expr]) -> sympy.Expr | None:
    """√(Σ c²), briefly simplified, |s| of a symbol read as s (lengths and magnitudes are
    positive as drawn); None where it is too long to try or keeps an abs."""
    if sum(sympy.count_ops(c) for c in components) > 40:
        return None
    unit = _along_a_unit_vector(components)
    if unit is not None:
        return unit
    squares = sum(c**2 for c in components)
    tidy = pythagorean(squares)  # exact and quick; trigsimp only where it does not apply
    size = sympy.sqrt(tidy if tidy is not None else sympy.factor(sympy.trigsimp(squares)))
    size = size.xreplace({a: a.args[0] for a in size.atoms(sympy.Abs) if a.args[0].is_Symbol})
    return None if size.atoms(sympy.Abs) else size


def _along_a_unit_vector(components: list[sympy.Expr]) -> sympy.Expr | None:
    """The length c of ``c·u`` where c is a monomial of symbols (``m*g``, ``mu*N``) common to
    the components and u a unit vector in the field (Σu² − 1 vanishes identically:
    ``(sin β, −cos β)``) — what trigsimp would find, without it (it took a new instructor's
    incline 0.15 s a force, cold, and the step's limit then cut the mistake search short).
    None for any other vector.

    >>> m, g, b = sympy.symbols("m g beta", positive=True)
    >>> _along_a_unit_vector([m*g*sympy.sin(b), -m*g*sympy.cos(b)])
    g*m
    >>> _along_a_unit_vector([m*g*sympy.sin(b), m*sympy.cos(b)]) is None
    True
    """
    nonzero = [c for c in components if c != 0]
    try:
        common = functools.reduce(sympy.gcd, nonzero)
    except (sympy.PolynomialError, ArithmeticError):
        return None
    coefficient, rest = common.as_coeff_Mul()
    factors = sympy.Mul.make_args(rest)
    monomial = all(
        f.is_Symbol or (f.is_Pow and f.base.is_Symbol and f.exp.is_Integer and f.exp > 0)
        for f in factors
    )
    if not monomial or not coefficient or not coefficient.is_Rational:
        return None
    squares = sympy.Add(*((c / common) ** 2 for c in nonzero)) - 1
    if identically_zero(squares) is not True:
        return None
    return abs(coefficient) * rest


def _positions(model: Model) -> set[sympy.Symbol]:
    return {coordinate_symbol(q) for q in model.coordinates}


def lever_arms(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    t: Term,
    misread: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """A force's moment with a wrong lever arm: one component of r × F only, or taken as
    if the force acted at another point of the scene."""
    assert t.force is not None and eq.origin is not None
    r = sub(model.points[t.force.at], eq.origin)
    f = t.force.vector
    halves = [red.reduce(r[0] * f[1]), red.reduce(-r[1] * f[0])]
    if all(h != 0 for h in halves):
        for written in halves:
            yield misread("moment_arm", t, written, detail="half")
    size = magnitude([red.reduce(c) for c in f])
    arm = distance([red.reduce(c) for c in r])
    if size is not None and arm is not None:  # |r|·|F|: the angle between them forgotten
        whole = sympy.expand(size * arm)
        if whole not in (t.expr, -t.expr):
            for written in (whole, -whole):
                yield misread("moment_arm", t, written, detail="whole")
    if t.force.spread is not None:  # a distributed load's resultant at the wrong point: a
        yield from resultant_points(model, red, eq, t, misread)  # load's end, named first
    for p in [p for p in model.points if p != t.force.at][:MAX_OTHER_POINTS]:
        written = red.reduce(cross(sub(model.points[p], eq.origin), f))
        if written != t.expr:
            yield misread("moment_arm", t, written, point=p, detail="point")


def resultant_points(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    t: Term,
    misread: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """A distributed load's resultant placed at the middle of the loaded length (right for
    a uniform load only), at its centroid measured from the wrong end (a third of the way
    from the large end of a triangle), or at either end of it."""
    assert t.force is not None and t.force.spread is not None and eq.origin is not None
    start, end = t.force.spread
    a, b = model.points[start], model.points[end]
    middle = tuple((p + q) / 2 for p, q in zip(a, b, strict=True))
    mirrored = tuple(p + q - c for p, q, c in zip(a, b, model.points[t.force.at], strict=True))
    for place, point in (
        (f"the middle of {start}{end}", middle),
        (f"its centroid measured from {end} instead of {start}", mirrored),
        (start, a),
        (end, b),
    ):
        written = red.reduce(cross(sub(point, eq.origin), t.force.vector))
        if written != t.expr:
            yield misread("resultant_point", t, written, point=place)


def moment_point_mistakes(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    row: int,
    is_zero: Callable[[sympy.Expr], bool],
    edit: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """Planar moment equations: the inertia side about the wrong point (parallel axis,
    transport term, EQ 8 where it fails) and forces and inertia about different points."""
    assert eq.origin is not None
    kin = body_kinematics(model, red, eq.body)
    inertia = next(t for t in eq.terms if t.role == "inertia")
    transport = next((t for t in eq.terms if t.role == "transport"), None)
    if transport is not None:
        yield from transport_slips(model, red, eq, kin, transport, is_zero, edit)
    points = [p for p in model.points if model.points[p] != eq.origin][:MAX_OTHER_POINTS]
    yield from inertia_about_others(model, red, eq, kin, inertia, points, edit)
    yield from moments_about_others(model, red, eq, row, kin, inertia, points)


def transport_slips(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    kin: BodyKinematics,
    transport: Term,
    is_zero: Callable[[sympy.Expr], bool],
    edit: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """The transport term m·r_QC × a_C left out: a parallel-axis slip where ΣM_Q = I_Q·α
    holds, else a missing transport term; and I_Q·α written where EQ 8 fails."""
    assert eq.origin is not None
    d2 = sum(c**2 for c in sub(kin.position, eq.origin))
    steiner = red.reduce(model.bodies[eq.body].mass * d2 * kin.alpha)  # m·d²·α
    eq8 = is_zero(transport.expr - steiner)  # ΣM_Q = I_Q·α holds here
    kind = "parallel_axis" if eq8 else "missing_transport_term"
    yield edit(kind, transport, None, subject=eq.body, correct=transport.expr, point=eq.point)
    if eq8 or model.impact is not None:  # EQ 8 is about accelerations, not an impact's jumps
        return
    icr = instantaneous_center(kin)
    at_icr = eq.point == ICR or (
        icr is not None and all(is_zero(a - b) for a, b in zip(icr, eq.origin, strict=True))
    )
    kind = "icr_misuse" if at_icr else "missing_transport_term"
    yield edit(
        kind,
        transport,
        steiner,
        subject=eq.body,
        correct=transport.expr - steiner,
        written=steiner,
        point=eq.point,
        detail="eq8",
    )


def inertia_about_others(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    kin: BodyKinematics,
    inertia: Term,
    points: list[str],
    edit: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """I about another point of the scene used where I_C belongs (parallel axis)."""
    body = model.bodies[eq.body]
    for p in points:
        if p == body.center:
            continue
        d2 = sum(c**2 for c in sub(model.points[p], kin.position))
        wrong_inertia = red.reduce(body.mass * d2 * kin.alpha)
        yield edit(
            "parallel_axis",
            inertia,
            inertia.expr + wrong_inertia,
            subject=eq.body,
            correct=inertia.expr,
            written=inertia.expr + wrong_inertia,
            point=p,
        )


def moments_about_others(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    row: int,
    kin: BodyKinematics,
    inertia: Term,
    points: list[str],
) -> Iterator[Mistake]:
    """The forces' moments about another point, or the inertia side about another point."""
    body = model.bodies[eq.body]
    forces = [t.force for t in eq.terms if t.role == "force" and t.force is not None]
    couples = sum((t.expr for t in eq.terms if t.role == "couple"), sympy.Integer(0))
    for p in points:
        q = model.points[p]
        about_p = sum(
            (red.reduce(cross(sub(model.points[f.at], q), f.vector)) for f in forces),
            sympy.Integer(0),
        )
        yield Mistake("wrong_point", row, about_p + couples - eq.rhs, subject=eq.body, point=p)
        if p == body.center:  # about C it is the missing transport term, found above
            continue
        inertia_about_p = inertia.expr + red.reduce(
            body.mass * cross(sub(kin.position, q), kin.acceleration)
        )
        yield Mistake(
            "wrong_point", row, eq.lhs - inertia_about_p, subject=eq.body, point=p, detail="inertia"
        )


def extra_forces(
    model: Model,
    red: Reduction,
    eq: ReferenceEquation,
    axis: int | None,
    edit: Callable[..., Mistake],
) -> Iterator[Mistake]:
    """A force that acts on another body put into this body's sum."""
    for f in model.forces:
        if f.body == eq.body:
            continue
        if axis is not None:
            term = red.reduce(f.vector[axis])
        elif eq.origin is not None:
            term = red.reduce(cross(sub(model.points[f.at], eq.origin), f.vector))
        else:
            continue
        if term != 0:
            yield edit("extra_force", None, term, subject=f.name, written=term, point=f.body)
