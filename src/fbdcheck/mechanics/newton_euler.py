"""The reference Newton–Euler equations of a planar scene (DESIGN.md §2).

Per body: ΣF = m·a_C (EQ 3), and for a rigid body the moment equation about
its declared point Q by the one formula that is always right (EQ 9):

    ΣM_Q = I_C·α + m·r_QC × a_C

with couples adding the same moment about every point. ``ICR`` as the moment
point means the point of the body whose velocity is zero, found from the
kinematics (so the student's EQ 8 shortcut is judged, not assumed).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..expressions import coordinate_symbol
from ..load import InputInvalid
from ..scene import CENTER, ICR
from .kinematics import Reduction
from .model import Model, Vector


def cross(a: Vector, b: Vector) -> sympy.Expr:
    """The z-component of a × b for planar vectors."""
    return a[0] * b[1] - a[1] * b[0]


def sub(a: Vector, b: Vector) -> Vector:
    return (a[0] - b[0], a[1] - b[1])


@dataclass
class ReferenceEquation:
    """One reference equation ``lhs = rhs`` (forces or moments = inertia terms), reduced."""

    body: str
    kind: str  # "force x", "force y", "moment"
    point: str | None
    lhs: sympy.Expr
    rhs: sympy.Expr
    accelerations: frozenset[sympy.Symbol] = frozenset()  # in the diagram's own coordinates

    @property
    def residual(self) -> sympy.Expr:
        return self.lhs - self.rhs

    @property
    def label(self) -> str:
        if self.kind == "moment":
            return f"{self.body}: moments about {self.point}"
        return f"{self.body}: forces along {self.kind[-1]}"


@dataclass
class BodyKinematics:
    position: Vector
    velocity: Vector
    acceleration: Vector
    omega: sympy.Expr
    alpha: sympy.Expr


def body_kinematics(model: Model, red: Reduction, body: str) -> BodyKinematics:
    b = model.bodies[body]
    r = (red.reduce(model.points[b.center][0]), red.reduce(model.points[b.center][1]))
    v = (red.derivative(r[0]), red.derivative(r[1]))
    a = (red.derivative(v[0]), red.derivative(v[1]))
    omega = red.derivative(b.angle) if b.angle is not None else sympy.Integer(0)
    alpha = red.derivative(omega)
    return BodyKinematics(r, v, a, omega, alpha)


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

    def accelerations(*exprs: sympy.Expr) -> frozenset[sympy.Symbol]:
        names = {str(s) for e in exprs for s in sympy.sympify(e).free_symbols}
        return frozenset(coordinate_symbol(q, 2) for q in model.coordinates if q in names)

    for name, body in model.bodies.items():
        kin = body_kinematics(model, red, name)
        translation = accelerations(*model.points[body.center])
        forces = [f for f in model.forces if f.body == name]
        total = (
            sum((f.vector[0] for f in forces), sympy.Integer(0)),
            sum((f.vector[1] for f in forces), sympy.Integer(0)),
        )
        for axis, k in (("x", 0), ("y", 1)):
            force = ReferenceEquation(
                name,
                f"force {axis}",
                None,
                red.reduce(total[k]),
                body.mass * kin.acceleration[k],
                accelerations(model.points[body.center][k]),
            )
            if force.residual != 0:  # 0 = 0 (nothing acts or moves along this axis) says nothing
                equations.append(force)
        if body.is_particle:
            continue
        point, q = moment_point(model, name, kin)
        applied = sum(
            (cross(sub(model.points[f.at], q), f.vector) for f in forces), sympy.Integer(0)
        )
        applied += sum((c.moment for c in model.couples if c.body == name), sympy.Integer(0))
        inertia = body.inertia * kin.alpha + body.mass * cross(
            sub(kin.position, q), kin.acceleration
        )
        rotation = accelerations(body.angle)
        if point != CENTER:
            rotation |= translation
        equations.append(
            ReferenceEquation(
                name, "moment", point, red.reduce(applied), red.reduce(inertia), rotation
            )
        )
    return equations
