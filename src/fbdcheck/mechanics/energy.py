"""Power of the forces that are not conservative: what makes T + V change (notes §3–4).

Weights, other constant forces and spring stiffness are conservative (their
work is −ΔV); every other force or couple contributes F·v_P at its material
point (EQ 10, EQ 17). A
rolling contact force does no work (its point is at rest); kinetic friction
and dampers do.

:func:`energy_integrals` writes the candidates for a first integral: T + V (EQ 12–14,
EQ 11 and the springs' ½k(ℓ − ℓ0)²) and the Jacobi integral Σ q̇·∂L/∂q̇ − L of a scene
driven at a prescribed rate. They are candidates only: whether one keeps its value on
the motion (its rate vanishes there) is decided by the verdicts' rank test.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy

from ..expressions import ExpressionError, parse_expression
from .kinematics import Reduction
from .model import Model
from .newton_euler import body_kinematics
from .symbols import TIME_SYMBOL, coordinate_symbol
from .vectors import Vector, cross3, dot, spin, squared_length, sub

if TYPE_CHECKING:  # annotations only
    from ..scene import Spring

__all__ = ["energy_integrals", "material_velocity", "nonconservative_power"]


def material_velocity(model: Model, red: Reduction, body: str, point: str) -> Vector:
    """Velocity of the body's material point at ``point``: v_C + ω × (r_P − r_C)."""
    kin = body_kinematics(model, red, body)
    p = tuple(red.reduce(c) for c in model.points[point])
    r = sub(p, kin.position)
    turning = cross3(kin.omega, r) if model.dimension == 3 else spin(kin.omega, r)
    return tuple(v + w for v, w in zip(kin.velocity, turning, strict=True))


def nonconservative_power(model: Model, red: Reduction) -> list[tuple[str, sympy.Expr]]:
    """(name, power) of each force and couple that can do non-conservative work."""
    out = []
    varying = {str(u) for u in model.unknowns} | set(model.coordinates) | {"t"}
    for f in model.forces:
        if f.kind in ("weight", "spring") and not _is_damped(model, f.source.text):
            continue
        names = {str(s).rstrip("'") for c in f.vector for s in c.free_symbols}
        if not names & varying:  # a constant force: its work is −ΔV of V = −F·r
            continue
        v = material_velocity(model, red, f.body, f.at)
        # a damped spring's spring part is in V: the work done is its damper's
        name = f"the damping of {f.name}" if f.kind == "spring" else f.name
        out.append((name, red.reduce(dot(f.vector, v))))
    for c in model.couples:
        omega = body_kinematics(model, red, c.body).omega
        if model.dimension == 3:
            power = dot(c.moment, omega)
        else:  # planar: the moment and ω are scalars
            assert not isinstance(c.moment, tuple) and not isinstance(omega, tuple)
            power = c.moment * omega
        out.append((f"couple {c.name}", red.reduce(power)))
    return out


def _is_damped(model: Model, name: str) -> bool:
    return any(s.name.text == name and s.damping is not None for s in model.scene.springs)


def energy_integrals(model: Model, red: Reduction) -> list[tuple[str, sympy.Expr]]:
    """(name, expression) of each candidate first integral, in the free coordinates: the
    energy T + V, and the Jacobi integral where it differs (a prescribed motion)."""
    potential = potential_energy(model, red)
    if potential is None:
        return []
    kinetic = kinetic_energy(model, red)
    out = [("the energy T + V", kinetic + potential)]
    rates = [
        coordinate_symbol(q, 1)
        for q in model.coordinates
        if coordinate_symbol(q, 1) not in red.substitutions
    ]
    lagrangian = kinetic - potential
    jacobi = sum((r * sympy.diff(lagrangian, r) for r in rates), sympy.Integer(0)) - lagrangian
    if sympy.expand(jacobi - out[0][1]) != 0:
        out.append(("the Jacobi integral", jacobi))
    return out


def kinetic_energy(
    model: Model, red: Reduction, translation: bool = True, rotation: bool = True
) -> sympy.Expr:
    """T = Σ ½·m·v_C² + ½·ω·I_C·ω (EQ 12–14), reduced to the free coordinates; or only the
    centres' part (``rotation=False``) or only the rotations' (``translation=False``)."""
    total = sympy.Integer(0)
    for name, b in model.bodies.items():
        kin = body_kinematics(model, red, name)
        if translation:
            total += b.mass * dot(kin.velocity, kin.velocity) / 2
        if not rotation:
            continue
        if model.dimension == 2 and b.inertia is not None:
            assert not isinstance(kin.omega, tuple)
            total += red.reduce(b.inertia) * kin.omega**2 / 2
        elif b.inertia_tensor is not None and kin.body_omega is not None:
            w = sympy.Matrix(kin.body_omega)
            total += (w.T * b.inertia_tensor.applyfunc(red.reduce) * w)[0] / 2
    return red.reduce(total)


def potential_energy(model: Model, red: Reduction) -> sympy.Expr | None:
    """V of the weights and other constant forces (−F·r at their points, EQ 11), constant
    planar couples (−M·angle) and springs (½k(ℓ − ℓ0)²); None if a spring cannot be read."""
    total = sympy.Integer(0)
    varying = {str(u) for u in model.unknowns} | set(model.coordinates) | {str(TIME_SYMBOL)}
    for f in model.forces:
        names = {str(s).rstrip("'") for c in f.vector for s in c.free_symbols}
        if f.kind in ("weight", "applied") and not names & varying:
            position = tuple(red.reduce(c) for c in model.points[f.at])
            total -= dot(f.vector, position)
    for spring in model.scene.springs:
        energy = _spring_energy(model, spring)
        if energy is None:
            return None
        total += red.reduce(energy)
    for c in model.couples:
        angle = model.bodies[c.body].angle
        constant = (
            not isinstance(c.moment, tuple)
            and not {str(s).rstrip("'") for s in c.moment.free_symbols} & varying
        )
        if model.dimension == 2 and constant and angle is not None:
            total -= c.moment * red.reduce(angle)
    return total


def _spring_energy(model: Model, spring: Spring) -> sympy.Expr | None:
    """½k(ℓ − ℓ0)² of one spring (a damper alone stores none); None if it cannot be read."""
    if spring.stiffness is None:
        return sympy.Integer(0)
    ends = [*spring.at, *([spring.anchor] if spring.anchor is not None else [])]
    if any(e.text not in model.points for e in ends[:2]):
        return None
    squared = squared_length(sub(model.points[ends[1].text], model.points[ends[0].text]))
    try:
        k = parse_expression(spring.stiffness.text, model.namespace)
        rest = (
            parse_expression(spring.natural_length.text, model.namespace)
            if spring.natural_length is not None
            else sympy.Integer(0)
        )
        length = (  # as stated (its square was checked against the ends), or √(d·d)
            parse_expression(spring.length.text, model.namespace)
            if spring.length is not None
            else sympy.sqrt(squared)
        )
    except ExpressionError:
        return None
    if rest == 0:
        return k * squared / 2
    return k * (length - rest) ** 2 / 2
