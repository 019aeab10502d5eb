"""The reference Newton–Euler equations of a planar scene (docs/design.md §2).

Per body: ΣF = m·a_C (EQ 3), and for a rigid body the moment equation about
its declared point Q by the one formula that is always right (EQ 9):

    ΣM_Q = I_C·α + m·r_QC × a_C

with couples adding the same moment about every point. ``ICR`` as the moment
point means the point of the body whose velocity is zero, found from the
kinematics (so the student's EQ 8 shortcut is judged, not assumed).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from enum import Enum

import sympy

from ..expressions import as_expr, symbols_in
from ..load import InputInvalid
from ..scene import CENTER, ICR
from .kinematics import Reduction
from .model import ForceModel, Model
from .symbols import coordinate_symbol
from .vectors import Vector, cross, cross3, rotation, sub, unit

__all__ = [
    "APPLIED",
    "BodyKinematics",
    "EquationKind",
    "ReferenceEquation",
    "Term",
    "accelerations",
    "body_kinematics",
    "frame_rate",
    "instantaneous_center",
    "moment_point",
    "reference_equations",
    "spatial_moments",
]


class EquationKind(str, Enum):
    """What a reference equation balances: forces along an axis of N, or moments about its
    point (planar; in 3D along an axis of the body frame). The values are the strings of the
    JSON output and of older code (``"force x"``, ``"moment"``, ``"moment z"`` ...)."""

    FORCE_X = "force x"
    FORCE_Y = "force y"
    FORCE_Z = "force z"
    MOMENT = "moment"
    MOMENT_X = "moment x"
    MOMENT_Y = "moment y"
    MOMENT_Z = "moment z"
    RESTITUTION = "restitution"  # an impact's normal velocities at a contact

    __hash__ = str.__hash__  # equal to its string, so it hashes like it

    def __str__(self) -> str:
        return self.value

    def __format__(self, spec: str) -> str:
        return format(self.value, spec)

    @classmethod
    def force(cls, axis: str) -> EquationKind:
        """Forces along ``axis`` (x, y or z)."""
        return cls(f"force {axis}")

    @classmethod
    def moment(cls, axis: str | None = None) -> EquationKind:
        """Planar moments (no axis), or 3D moments along the body's ``axis``."""
        return cls("moment" if axis is None else f"moment {axis}")

    @property
    def is_force(self) -> bool:
        """ΣF along an axis of N."""
        return self in _FORCE_KINDS

    @property
    def is_moment(self) -> bool:
        """ΣM about the equation's point."""
        return not self.is_force and self is not EquationKind.RESTITUTION

    @property
    def axis(self) -> str | None:
        """x, y or z; None for a planar moment equation (about the normal of the plane)."""
        return _AXES[self]

    @property
    def axis_index(self) -> int | None:
        """0, 1 or 2 for the axis; None for a planar moment equation."""
        return None if self.axis is None else "xyz".index(self.axis)


_FORCE_KINDS = frozenset({EquationKind.FORCE_X, EquationKind.FORCE_Y, EquationKind.FORCE_Z})
_AXES: dict[EquationKind, str | None] = {
    EquationKind.FORCE_X: "x",
    EquationKind.FORCE_Y: "y",
    EquationKind.FORCE_Z: "z",
    EquationKind.MOMENT: None,
    EquationKind.MOMENT_X: "x",
    EquationKind.MOMENT_Y: "y",
    EquationKind.MOMENT_Z: "z",
    EquationKind.RESTITUTION: None,
}

APPLIED = ("force", "couple")  # roles on the left-hand side; the rest are inertia terms


@dataclass
class Term:
    """One named contribution to a reference equation, reduced.

    ``role`` is ``force`` or ``couple`` (left-hand side: a component or a moment),
    ``inertia`` (m·a_C along an axis, or I_C·α), ``transport`` (m·r_QC × a_C, EQ 9)
    or ``gyroscopic`` (ω × I_C·ω); in a restitution relation ``separation`` (the normal
    relative velocity after) and ``approach`` (e times the one before). The diagnosis of
    wrong equations edits these.
    """

    role: str
    name: str
    expr: sympy.Expr
    force: ForceModel | None = None


@dataclass
class ReferenceEquation:
    """One reference equation ``lhs = rhs`` (forces or moments = inertia terms), reduced."""

    body: str
    kind: EquationKind  # equal to "force x", "force y", "moment"; 3D "moment x" ...
    point: str | None
    terms: list[Term]
    accelerations: frozenset[sympy.Symbol] = frozenset()  # in the diagram's own coordinates
    origin: Vector | None = None  # the moment point's position (planar moment equations)
    impulsive: bool = False  # over an impact: impulses and momenta, not forces and rates
    lhs: sympy.Expr = field(init=False)
    rhs: sympy.Expr = field(init=False)

    def __post_init__(self) -> None:
        self.lhs = sympy.Add(*(t.expr for t in self.terms if t.role in APPLIED))
        self.rhs = sympy.Add(*(t.expr for t in self.terms if t.role not in APPLIED))

    @functools.cached_property
    def residual(self) -> sympy.Expr:
        """``lhs - rhs``, made once (the terms are not changed after: a variant is a copy)."""
        return self.lhs - self.rhs

    @property
    def is_force(self) -> bool:
        """ΣF along an axis (else a moment equation)."""
        return self.kind.is_force

    @property
    def axis(self) -> str | None:
        """The axis of the equation; None for a planar moment equation."""
        return self.kind.axis

    @property
    def label(self) -> str:
        if self.kind is EquationKind.RESTITUTION:
            return f"restitution at {self.point}"
        if self.impulsive and self.kind.is_force:
            return f"{self.body}: impulse and momentum along {self.kind.axis}"
        if self.impulsive:
            return f"{self.body}: angular impulse and momentum about {self.point}"
        if self.kind.is_force:
            return f"{self.body}: forces along {self.kind.axis}"
        about = f"{self.body}: moments about {self.point}"
        return (
            about if self.kind.axis is None else f"{about}, along the body's {self.kind.axis} axis"
        )


@dataclass
class BodyKinematics:
    position: Vector
    rate: Vector | Reduction  # the velocity, or the reduction that differentiates position
    acceleration: Vector
    omega: sympy.Expr | Vector  # planar: a scalar (ccw); 3D: a vector in N components
    alpha: sympy.Expr | Vector
    body_omega: Vector | None = None  # 3D: ω in the body frame's components

    @functools.cached_property
    def velocity(self) -> Vector:
        """The centre's velocity, made when asked for (the Newton–Euler equations need only
        the acceleration, found from the position directly)."""
        if isinstance(self.rate, Reduction):
            return tuple(self.rate.derivative(c) for c in self.position)
        return self.rate


def body_kinematics(model: Model, red: Reduction, body: str) -> BodyKinematics:
    """Centre position, velocity, acceleration; ω and α (scalars planar, vectors in 3D)."""
    b = model.bodies[body]
    r = tuple(red.reduce(c) for c in model.points[b.center])
    if model.impact is not None:  # over an impact: the jumps in velocity stand for the rates
        m = model.impact[body]
        return BodyKinematics(r, m.velocity_after, m.velocity_jump, m.omega_after, m.omega_jump)
    a = tuple(red.second_derivative(c) for c in r)
    if model.dimension == 2:
        omega = red.derivative(b.angle) if b.angle is not None else sympy.Integer(0)
        return BodyKinematics(r, red, a, omega, red.derivative(omega))
    if b.rotation is None or b.frame is None:  # a particle (a rigid body has both)
        zero = (sympy.Integer(0),) * 3
        return BodyKinematics(r, red, a, zero, zero)
    rot = b.rotation.applyfunc(red.reduce)
    body_rate = [red.reduce(c) for c in frame_rate(model, red, b.frame)]
    omega = tuple(rot * sympy.Matrix(body_rate))
    alpha = tuple(red.derivative(c) for c in omega)
    return BodyKinematics(r, red, a, omega, alpha, tuple(body_rate))


def frame_rate(model: Model, red: Reduction, name: str) -> sympy.Matrix:
    """ω of frame ``name`` in N, in its own components: each rotation's rate, carried through
    the rotations after it (the derivative of a rotation sequence, without simplifying)."""
    if name not in model.frame_chain:
        return sympy.zeros(3, 1)
    parent, chain = model.frame_chain[name]
    turns = [rotation(axis, angle, 3) for axis, angle in chain]
    after = sympy.eye(3)
    rate = sympy.zeros(3, 1)
    for (axis, angle), turn in zip(reversed(chain), reversed(turns), strict=True):
        rate += after.T * unit(axis) * red.derivative(angle)
        after = turn * after
    return rate + after.T * frame_rate(model, red, parent)


def instantaneous_center(kin: BodyKinematics) -> Vector | None:
    """The point of the body with zero velocity: r_C + (−v_y, v_x)/ω; None if ω ≡ 0."""
    if kin.omega == 0:
        return None
    return (
        kin.position[0] - kin.velocity[1] / kin.omega,
        kin.position[1] + kin.velocity[0] / kin.omega,
    )


def moment_point(model: Model, body: str, kin: BodyKinematics) -> tuple[str, Vector]:
    """The declared moment point of a body (default its centre) and its position."""
    node = model.moment_points.get(body)
    name = node.text if node is not None else CENTER
    if name == CENTER:
        return CENTER, kin.position
    if name == ICR and model.dimension == 3:
        assert node is not None
        raise InputInvalid([node.error("ICR is a planar idea; in 3D take moments about a point")])
    if name == ICR:
        icr = instantaneous_center(kin)
        if icr is None:
            assert node is not None
            message = (
                f"{body!r} does not rotate (its angle is constant), so it has no instantaneous"
                " centre of rotation; take moments about C or a named point"
            )
            raise InputInvalid([node.error(message)])
        return ICR, icr
    return name, model.points[name]


def reference_equations(model: Model, red: Reduction) -> list[ReferenceEquation]:
    """ΣF = m·a_C per body and ΣM_Q = I_C·α + m·r_QC × a_C per rigid body, reduced."""
    equations: list[ReferenceEquation] = []

    for name, body in model.bodies.items():
        kin = body_kinematics(model, red, name)
        along = [accelerations(model, c) for c in model.points[body.center]]
        translation = frozenset().union(*along)
        forces = [f for f in model.forces if f.body == name]
        for axis, k in zip("xyz", range(model.dimension), strict=False):
            terms = [Term("force", f.name, red.reduce(f.vector[k]), f) for f in forces]
            terms = [t for t in terms if t.expr != 0]
            terms.append(Term("inertia", name, body.mass * kin.acceleration[k]))
            force = ReferenceEquation(
                name,
                EquationKind.force(axis),
                None,
                terms,
                along[k],
            )
            if force.residual != 0:  # 0 = 0 (nothing acts or moves along this axis) says nothing
                equations.append(force)
        if body.is_particle:
            continue
        if model.dimension == 3:
            equations += spatial_moments(model, red, name, kin, forces, translation)
            continue
        point, q = moment_point(model, name, kin)
        terms = [
            Term("force", f.name, red.reduce(cross(sub(model.points[f.at], q), f.vector)), f)
            for f in forces
        ]
        terms = [t for t in terms if t.expr != 0]
        terms += [Term("couple", c.name, c.moment) for c in model.couples if c.body == name]
        assert body.inertia is not None  # a planar rigid body
        terms.append(Term("inertia", name, body.inertia * kin.alpha))
        if point != CENTER:
            transport = body.mass * cross(sub(kin.position, q), kin.acceleration)
            terms.append(Term("transport", name, red.reduce(transport)))
        rotation = accelerations(model, body.angle)
        if point != CENTER:
            rotation |= translation
        equations.append(ReferenceEquation(name, EquationKind.moment(), point, terms, rotation, q))
    if model.impact is not None:
        for eq in equations:
            eq.impulsive = True
        equations += restitution_equations(model)
    return equations


def restitution_equations(model: Model) -> list[ReferenceEquation]:
    """(v_B⁺ − v_A⁺)·n = −e·(v_B⁻ − v_A⁻)·n at each stated contact (mechanics.impulse)."""
    from .impulse import restitution_parts  # an impact's parts: loaded only for one

    assert model.impact is not None
    centres = {name: model.points[b.center] for name, b in model.bodies.items()}
    out = []
    for r in model.restitution:
        after, approach = restitution_parts(r, model.impact, centres, model.points[r.at])
        terms = [Term("separation", r.name, after), Term("approach", r.name, approach)]
        out.append(ReferenceEquation(r.second, EquationKind.RESTITUTION, r.at, terms))
    return out


def accelerations(model: Model, *exprs: sympy.Expr) -> frozenset[sympy.Symbol]:
    """The accelerations of the coordinates that ``exprs`` mention (for aiming feedback)."""
    positions = {coordinate_symbol(q): q for q in model.coordinates}
    found = {
        positions[s] for e in exprs for s in symbols_in(as_expr(e), model.symbols) if s in positions
    }
    return frozenset(coordinate_symbol(q, 2) for q in found)


def spatial_moments(
    model: Model, red: Reduction, name: str, kin: BodyKinematics, forces: list, translation
) -> list[ReferenceEquation]:
    """ΣM_Q = I_C·α + ω × (I_C·ω) + m·r_QC × a_C, three components in N (docs/design.md §2)."""
    body = model.bodies[name]
    assert body.rotation is not None  # a 3D rigid body has its frame (and inertia tensor)
    point, q = moment_point(model, name, kin)
    # Euler's form, in the body frame: I·α + ω × (I·ω) + m·r_QC × a_C, with I constant there
    to_body = body.rotation.applyfunc(red.reduce).T
    inertia = body.inertia_tensor
    w = sympy.Matrix(kin.body_omega)
    dw = w.applyfunc(red.derivative)  # α in body components (ω × ω = 0)
    gyroscopic = sympy.Matrix(cross3(tuple(w), tuple(inertia * w)))
    transport = to_body * sympy.Matrix(cross3(sub(kin.position, q), kin.acceleration))
    arms = [
        (f, to_body * sympy.Matrix(cross3(sub(model.points[f.at], q), f.vector))) for f in forces
    ]
    couples = [(c, to_body * sympy.Matrix(c.moment)) for c in model.couples if c.body == name]
    rotation = accelerations(model, *body.rotation)
    if point != CENTER:
        rotation |= translation
    out = []
    for k, axis in enumerate("xyz"):
        terms = [Term("force", f.name, red.reduce(arm[k]), f) for f, arm in arms]
        terms += [Term("couple", c.name, red.reduce(m[k])) for c, m in couples]
        terms = [t for t in terms if t.expr != 0]
        terms.append(Term("inertia", name, red.reduce((inertia * dw)[k])))
        terms.append(Term("gyroscopic", name, red.reduce(gyroscopic[k])))
        if point != CENTER:
            terms.append(Term("transport", name, red.reduce(body.mass * transport[k])))
        equation = ReferenceEquation(name, EquationKind.moment(axis), point, terms, rotation)
        if equation.residual != 0:
            out.append(equation)
    return out
