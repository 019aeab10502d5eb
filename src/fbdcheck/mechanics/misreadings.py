"""The reference as a student who misreads the motion derives it: whole-scene edits.

A slip of one term (feedback's ``sign``, ``missing_force`` …) edits one reference
equation; a misreading of the scene's motion edits every equation it touches at
once, the way the student's own derivation would carry it through. Each function
here finds such a misreading from the scene's physics and returns the edited
equations as residuals (lhs − rhs) by reference row; mechanics.mistakes makes them
into candidate mistakes:

- :func:`support_fixed` — a body in contact with a moving body (``contacts:`` with
  ``between: [body, support]``) as if the support were fixed: the acceleration of
  the support's material point at the contact left out of the body's acceleration;
- :func:`friction_reversed` — kinetic friction whose sense comes from the slip of the
  contact point, drawn against the motion of the centre instead (where the scene's
  stated motion shows the centre moving against the slip);
- :func:`frame_still` — a frame turned at a prescribed rate (an angle in time ``t``)
  treated as still: the acceleration as seen in the turning frame, without the
  centrifugal and Coriolis parts of that rotation;
- :func:`linearized` — sin q ≈ q, cos q ≈ 1 and products of small quantities dropped:
  the equations to first order in a coordinate q, its rate and its acceleration.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import sympy

from ..expressions import ExpressionError, parse_expression
from ..load import InputInvalid
from ..scene import CENTER, ContactKind, FrictionSpec
from .kinematics import Reduction
from .linearization import about, first_order
from .model import Model
from .newton_euler import ReferenceEquation, body_kinematics, reference_equations
from .symbols import TIME_SYMBOL, coordinate_symbol
from .vectors import Vector, cross, cross3, dot, spin, sub

Edits = dict[int, sympy.Expr]
"""Reference row → its residual (lhs − rhs) as the misreading gives it."""

POINT_CONTACTS = (ContactKind.ROLLING, ContactKind.PIN, ContactKind.SLIDER)
MAX_SINGLY = 2  # coordinates linearized one by one, at most (else only all together)
DRAWN = ("applied", "reaction")  # a declared force, and the other body's side of a between:


@dataclass
class Misreading:
    """One misreading of the motion: what it concerns and the equations it changes."""

    subject: str  # the support, the friction force, the frame, the coordinates
    edits: Edits
    rows: frozenset[int]  # the equations it concerns (changed or not): a body's, or all
    point: str = ""  # the contact point (a support)
    detail: str = ""  # the support's acceleration, the prescribed rate, the coordinates


def text(expr: sympy.Expr | Vector) -> str:
    """An expression or vector in the input syntax: ``[X'', 0]``, ``Omega^2``."""
    if isinstance(expr, tuple):
        return "[" + ", ".join(text(c) for c in expr) + "]"
    return sympy.sstr(expr).replace("**", "^")


def rows_of(reference: list[ReferenceEquation], *bodies: str) -> frozenset[int]:
    """The reference equations of the bodies."""
    return frozenset(i for i, eq in enumerate(reference) if eq.body in bodies)


def derived(reference: list[ReferenceEquation]) -> list[int]:
    """The equations as the scene derives them, one per body, kind and point — not a
    combination appended to them (a student's direction, whose kind is its first row's)."""
    keys = [(eq.body, eq.kind, eq.point) for eq in reference]
    return [i for i, key in enumerate(keys) if keys.count(key) == 1]


# A moving support ------------------------------------------------------------------------


def material_acceleration(model: Model, red: Reduction, body: str, point: str) -> Vector:
    """Acceleration of the body's material point at ``point``: a_C + α × r + ω × (ω × r)."""
    kin = body_kinematics(model, red, body)
    r = sub(tuple(red.reduce(c) for c in model.points[point]), kin.position)
    if model.dimension == 3:
        assert isinstance(kin.omega, tuple) and isinstance(kin.alpha, tuple)
        turning = cross3(kin.alpha, r)
        inward = cross3(kin.omega, cross3(kin.omega, r))
    else:
        turning = spin(kin.alpha, r)
        inward = spin(kin.omega, spin(kin.omega, r))
    return tuple(
        red.reduce(sympy.expand(a + b + c))
        for a, b, c in zip(kin.acceleration, turning, inward, strict=True)
    )


def inertia_with(model: Model, red: Reduction, eq: ReferenceEquation, shift: Vector) -> sympy.Expr:
    """How much the inertia side of ``eq`` changes when the body's a_C becomes a_C − shift:
    −m·shift along a force equation's axis, −m·r_QC × shift about a point Q ≠ C."""
    body = model.bodies[eq.body]
    if eq.kind.is_force:
        assert eq.kind.axis_index is not None
        return -body.mass * shift[eq.kind.axis_index]
    if eq.point in (None, CENTER):
        return sympy.Integer(0)
    kin = body_kinematics(model, red, eq.body)
    if model.dimension == 2:
        assert eq.origin is not None
        return -body.mass * cross(sub(kin.position, eq.origin), shift)
    assert body.rotation is not None and eq.kind.axis_index is not None and eq.point is not None
    to_body = body.rotation.applyfunc(red.reduce).T
    arm = sub(kin.position, tuple(red.reduce(c) for c in model.points[eq.point]))
    return -body.mass * (to_body * sympy.Matrix(cross3(arm, shift)))[eq.kind.axis_index]


def support_fixed(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> Iterator[Misreading]:
    """Each body in a point contact with a moving body (``between: [body, support]``), its
    equations derived as if the support were at rest: a_C relative to the support's
    material point at the contact, that point's own acceleration left out."""
    for contact in model.scene.contacts:
        support = contact.other
        if support is None or ContactKind(contact.kind.text) not in POINT_CONTACTS:
            continue
        body, at = contact.body.text, contact.at.text
        if body not in model.bodies or support.text not in model.bodies:
            continue
        shift = material_acceleration(model, red, support.text, at)
        if all(c == 0 for c in shift):  # the support is fixed after all
            continue
        edits: Edits = {}
        for i in derived(reference):
            eq = reference[i]
            if eq.body == body:
                change = red.reduce(inertia_with(model, red, eq, shift))
                if sympy.expand(change) != 0:
                    edits[i] = eq.residual - change  # residual = lhs − inertia side
        if edits:
            rows = rows_of(reference, body)
            yield Misreading(support.text, edits, rows, point=at, detail=text(shift))


# Kinetic friction against the motion of the centre -----------------------------------------


def stated_state(model: Model) -> dict[sympy.Symbol, sympy.Expr]:
    """The motion the problem states: its ``initial:`` state, overridden by its ``instant:``."""
    return {**model.initial, **model.instant}


def moves_against(model: Model, red: Reduction, body: str, slip: Vector) -> bool:
    """Whether, at the stated state, the body's centre moves against the slip direction
    (v_C · slip < 0 for every positive value of the given constants)."""
    state = stated_state(model)
    if not state:
        return False
    v = body_kinematics(model, red, body).velocity
    along = sympy.expand(red.reduce(dot(v, slip)).xreplace(state))
    if along.free_symbols - set(model.given.values()):
        return False  # the state leaves the sense open
    return bool(along.is_negative)


def slip_direction(model: Model, spec: FrictionSpec) -> Vector | None:
    """The stated slip direction of a kinetic friction, in N components."""
    try:
        parts = [parse_expression(c.text, model.namespace) for c in spec.components]
    except ExpressionError:  # pragma: no cover - the model has read it already
        return None
    column = sympy.Matrix(parts)
    if spec.frame is not None:
        if spec.frame.text not in model.frames:
            return None
        column = model.frames[spec.frame.text] * column
    return tuple(column)


def friction_reversed(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> Iterator[Misreading]:
    """Each kinetic friction (``friction: {mu, normal, slip}``) whose body's centre moves
    against the slip at the stated state, its sense flipped in every equation it is in
    (on the other body too, for a ``between:``): friction against the motion of the
    centre instead of against the slip of the contact point."""
    for force in model.scene.forces:
        spec = force.vector
        if not isinstance(spec, FrictionSpec) or force.body.text not in model.bodies:
            continue
        slip = slip_direction(model, spec)
        if slip is None or not moves_against(model, red, force.body.text, slip):
            continue
        name = force.name.text
        edits: Edits = {}
        for i, eq in enumerate(reference):
            for t in eq.terms:
                f = t.force
                if f is not None and f.kind in DRAWN and f.source.text == name:
                    edits[i] = edits.get(i, eq.residual) - 2 * t.expr
        bodies = {reference[i].body for i in edits}
        if edits:
            yield Misreading(name, edits, rows_of(reference, *bodies))


# A prescribed rotation treated as still ----------------------------------------------------


class StillFrames(Reduction):
    """The reduction, with time derivatives taken as if every prescribed angle stood
    still: d/dt without its explicit ∂/∂t (the rates of the coordinates only)."""

    def derivative(self, expr: sympy.Expr) -> sympy.Expr:
        reduced = self.reduce(expr)
        total = sympy.Integer(0)
        for q in self.coordinates:
            q0, q1, q2 = (coordinate_symbol(q, k) for k in range(3))
            total += sympy.diff(reduced, q0) * q1 + sympy.diff(reduced, q1) * q2
        return self.reduce(total)

    def second_derivative(self, expr: sympy.Expr) -> sympy.Expr:
        return self.derivative(self.derivative(expr))  # d/dt twice, as a whole (above)


def prescribed_rates(model: Model) -> dict[str, sympy.Expr]:
    """Frame → the rate of its prescribed turning (∂/∂t of its angles), for the frames
    turned in time — provided time enters the geometry nowhere else (no point, body angle
    or constraint written in ``t``: freezing time would then freeze more than a frame)."""
    rates: dict[str, sympy.Expr] = {}
    for name, (_, chain) in model.frame_chain.items():
        rate = sum((sympy.diff(angle, TIME_SYMBOL) for _, angle in chain), sympy.Integer(0))
        if rate != 0:
            rates[name] = sympy.simplify(rate)
    if not rates or time_outside_frames(model):
        return {}
    return rates


def time_outside_frames(model: Model) -> bool:
    """Whether time ``t`` is written in a point, a body's angle or a constraint."""
    if any(TIME_SYMBOL in r.free_symbols for _, r in model.constraints):
        return True
    if any(
        b.angle is not None and TIME_SYMBOL in b.angle.free_symbols for b in model.bodies.values()
    ):
        return True
    for spec in model.scene.points.values():
        for c in spec.components:
            try:
                if TIME_SYMBOL in parse_expression(c.text, model.namespace).free_symbols:
                    return True
            except ExpressionError:  # pragma: no cover - the model has read it already
                return True
    return False


def frame_still(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> Iterator[Misreading]:
    """Every body's equations with the prescribed rotations treated as still: inertia terms
    from the acceleration seen in the turning frame (centrifugal and Coriolis parts of the
    prescribed rate dropped; and ω, α, ω × I·ω of a body turning with it)."""
    rates = prescribed_rates(model)
    if not rates:
        return
    still = StillFrames(red.coordinates, dict(red.substitutions))
    try:
        misread = reference_equations(model, still)
    except InputInvalid:  # e.g. an ICR that does not exist in the still frame
        return
    by_kind = {(eq.body, eq.kind, eq.point): eq for eq in misread}
    frame, rate = next(iter(rates.items()))
    for body in model.bodies:
        edits: Edits = {}
        for i in derived(reference):
            eq = reference[i]
            if eq.body != body:
                continue
            other = by_kind.get((eq.body, eq.kind, eq.point))  # none: no inertia side left
            residual = eq.lhs - (other.rhs if other is not None else 0)  # the still inertia
            if sympy.expand(residual - eq.residual) != 0:
                edits[i] = residual
        if edits:
            yield Misreading(frame, edits, rows_of(reference, body), detail=text(rate))


# Small angles -------------------------------------------------------------------------------


def trig_coordinates(model: Model, red: Reduction, reference: list[ReferenceEquation]) -> list[str]:
    """The free coordinates that appear inside a sine or cosine of the reference."""
    inside: set[sympy.Symbol] = set()
    for eq in reference:
        for f in eq.residual.atoms(sympy.sin, sympy.cos):
            inside |= f.args[0].free_symbols
    return [q for q in red.free_positions if coordinate_symbol(q) in inside]


def away_from_zero(model: Model, q: str) -> bool:
    """Whether the problem's ``instant:`` puts the coordinate at a value other than 0 (a top
    at θ = π/2): no small-angle reading of it then (a new student's gyroscope was offered
    "right only near psi = theta = phi = 0")."""
    value = model.instant.get(coordinate_symbol(q))
    return value is not None and value != 0


def linearized(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> Iterator[Misreading]:
    """The equations linearized about q = 0 for the coordinates q inside a sine or cosine: all
    of them together (a small-oscillation analysis linearizes every angle), and each alone
    where there are two (a pendulum on a cart, whose other coordinate is no angle, has one;
    beyond two — Euler angles — only all together, to bound the candidates)."""
    angles = [q for q in trig_coordinates(model, red, reference) if not away_from_zero(model, q)]
    groups = ([[q] for q in angles] if len(angles) <= MAX_SINGLY else []) + (
        [angles] if len(angles) > 1 else []
    )
    for group in groups:
        edits: Edits = {}
        for i, eq in enumerate(reference):
            small = first_order(eq.residual, group)
            if small is None:  # not linear at zero: no small-angle version of this scene
                edits = {}
                break
            if small != 0 and small != eq.residual:
                edits[i] = small
        if edits:
            everything = frozenset(range(len(reference)))
            yield Misreading(", ".join(group), edits, everything, detail=" = ".join(group))


def other_equilibrium(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> Iterator[Misreading]:
    """In a ``linearize:`` problem, the equations linearized about the other equilibrium of
    an angle (q0 + π: the inverted pendulum for the hanging one), the deviation still
    called q — what a student gets from sin q ≈ −q where sin q ≈ q was meant."""
    if model.linearize is None:
        return
    full = reference_equations(model, red)
    rows = {(eq.body, eq.kind, eq.point): i for i, eq in enumerate(reference)}
    for q in trig_coordinates(model, red, full):
        flipped = {**model.linearize, q: model.linearize[q] + sympy.pi}
        shift = {coordinate_symbol(q): coordinate_symbol(q) + flipped[q]}
        keep = {p: v for p, v in model.linearize.items() if p != q}
        edits: Edits = {}
        for eq in full:
            i = rows.get((eq.body, eq.kind, eq.point))
            small = (
                about(keep, eq.residual.xreplace(shift)) if keep else eq.residual.xreplace(shift)
            )
            small = first_order(small, [q]) if small is not None else None
            if i is not None and small is not None and small != reference[i].residual:
                edits[i] = small
        if edits:
            value = text(flipped[q])
            asked = text(model.linearize[q])
            yield Misreading(q, edits, frozenset(range(len(reference))), asked, detail=value)


FINDERS: dict[str, Callable[[Model, Reduction, list[ReferenceEquation]], Iterator[Misreading]]] = {
    "friction_direction": friction_reversed,
    "moving_support": support_fixed,
    "rotating_frame": frame_still,
    "linearized": linearized,
    "wrong_equilibrium": other_equilibrium,
}
"""Each whole-scene kind of mistake (docs/feedback.md) and the misreading that makes it."""

_MADE: dict[int, tuple[list[ReferenceEquation], dict[str, list[Misreading]]]] = {}


def of_scene(
    model: Model, red: Reduction, reference: list[ReferenceEquation]
) -> dict[str, list[Misreading]]:
    """Every misreading of a scene by kind, made once for all its reference equations (the
    last few scenes are remembered, by their reference). A reference that extends a
    remembered one by equations of its own (a student's direction, verdicts.projection)
    shares its misreadings: they edit the scene's own equations, not a combination."""
    made = _MADE.get(id(reference))
    if made is not None and made[0] is reference:
        return made[1]
    for known, found in _MADE.values():
        if len(known) < len(reference) and all(
            a is b for a, b in zip(known, reference[: len(known)], strict=True)
        ):
            return found
    if len(_MADE) >= 8:
        _MADE.clear()
    found = {kind: list(find(model, red, reference)) for kind, find in FINDERS.items()}
    _MADE[id(reference)] = (reference, found)
    return found
