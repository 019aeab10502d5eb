"""Power of the forces that are not conservative: what makes T + V change (notes §3–4).

Weights, other constant forces and spring stiffness are conservative (their
work is −ΔV); every other force or couple contributes F·v_P at its material
point (EQ 10, EQ 17). A
rolling contact force does no work (its point is at rest); kinetic friction
and dampers do.
"""

from __future__ import annotations

import sympy

from .kinematics import Reduction
from .model import Model
from .newton_euler import body_kinematics
from .vectors import Vector, cross3, dot, spin, sub

__all__ = ["material_velocity", "nonconservative_power"]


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
        out.append((f.name, red.reduce(dot(f.vector, v))))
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
