"""Impulse and momentum over an impact (``impact:``, docs/format.md).

Over the instant of an impact the positions do not change and finite forces (weights,
springs) give no impulse; each impulse Ĵ at a point changes the momenta:

    Σ Ĵ = m·(v⁺ − v⁻)                         (linear impulse and momentum)
    Σ r_QP × Ĵ = I_C·(ω⁺ − ω⁻) + m·r_QC × (v⁺ − v⁻)    (angular, about any point Q)

— the Newton–Euler equations with the accelerations replaced by the jumps in velocity,
which is how :mod:`.newton_euler` builds them. A coefficient of restitution e at a
contact adds (v_B⁺ − v_A⁺)·n = −e·(v_B⁻ − v_A⁻)·n for the two contact points' velocities.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy

from .vectors import Vector, dot, spin, sub

if TYPE_CHECKING:
    from .model import _SceneReader


@dataclass
class Motion:
    """A body's velocity (of its centre) and angular velocity, before and after."""

    velocity_before: Vector
    omega_before: sympy.Expr
    velocity_after: Vector
    omega_after: sympy.Expr

    @property
    def velocity_jump(self) -> Vector:
        return sub(self.velocity_after, self.velocity_before)

    @property
    def omega_jump(self) -> sympy.Expr:
        return self.omega_after - self.omega_before


@dataclass
class RestitutionModel:
    """(v_second⁺ − v_first⁺)·n + e·(v_second⁻ − v_first⁻)·n = 0 at ``at`` (``first`` None:
    the fixed surface)."""

    first: str | None
    second: str
    at: str
    normal: Vector
    e: sympy.Expr
    name: str


def impact_motions(reader: _SceneReader) -> dict[str, Motion]:
    """``impact:``: each body's velocities before (default at rest) and after."""
    assert reader.scene.impact is not None
    zero = (sympy.Integer(0), sympy.Integer(0))
    motions = {}
    for m in reader.scene.impact.motions:
        parts = [
            reader.vector(m.velocity_before) if m.velocity_before else zero,
            reader.expr(m.omega_before) if m.omega_before else sympy.Integer(0),
            reader.vector(m.velocity_after) if m.velocity_after else zero,
            reader.expr(m.omega_after) if m.omega_after else sympy.Integer(0),
        ]
        if all(p is not None for p in parts):
            motions[m.body.text] = Motion(*parts)  # type: ignore[arg-type]
    return motions


def restitutions(reader: _SceneReader) -> list[RestitutionModel]:
    """Each coefficient of restitution of the impact, with its contact normal."""
    assert reader.scene.impact is not None
    out: list[RestitutionModel] = []
    for r in reader.scene.impact.restitutions:
        normal, e = reader.vector(r.normal), reader.expr(r.e)
        if normal is None or e is None:
            continue
        value = e.xreplace(reader.given_values)
        if value.is_number and value.is_comparable and not 0 <= value <= 1:
            stated = "" if value == e else f" (= {value})"
            reader.errors.append(
                r.e.error(
                    f"a coefficient of restitution is between 0 and 1, not {r.e.text}{stated}"
                )
            )
            continue
        first = r.bodies[1].text if len(r.bodies) == 2 else None
        name = f"restitution at {r.at.text}"
        out.append(RestitutionModel(first, r.bodies[0].text, r.at.text, normal, e, name))
    return out


def point_velocity(motion: Motion, centre: Vector, point: Vector, after: bool) -> Vector:
    """The velocity of the body's material point at ``point``: v_C + ω × (P − C)."""
    v = motion.velocity_after if after else motion.velocity_before
    w = motion.omega_after if after else motion.omega_before
    turn = spin(w, sub(point, centre))
    return (v[0] + turn[0], v[1] + turn[1])


def restitution_parts(
    r: RestitutionModel, motions: dict[str, Motion], centres: dict[str, Vector], at: Vector
) -> tuple[sympy.Expr, sympy.Expr]:
    """The restitution relation's two parts, whose sum is zero when it holds: the normal
    relative velocity after, (v_B⁺ − v_A⁺)·n, and e times the one before (the approach)."""

    def normal_speed(after: bool) -> sympy.Expr:
        second = point_velocity(motions[r.second], centres[r.second], at, after)
        if r.first is None:
            return dot(second, r.normal)
        first = point_velocity(motions[r.first], centres[r.first], at, after)
        return dot(sub(second, first), r.normal)

    return normal_speed(True), r.e * normal_speed(False)


__all__ = ["Motion", "RestitutionModel", "point_velocity", "restitution_parts"]
