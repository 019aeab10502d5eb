"""Contacts as kinematic facts: the constraints a contact implies, from the geometry.

A rolling contact or a pin says the body's material point there is at rest:
v_C + ω × (r_P − r_C) = 0, each component a velocity-level constraint. A slider
says it has no velocity along the surface normal; an inextensible string over
a fixed pulley, that its two strands' lengths change by opposite amounts. The
student's constraints among the coordinates the contacts relate are checked
against these: ``y = -r*theta`` for a yo-yo whose contact gives
``y' = r*theta'`` is flagged, and not used. A constraint on other coordinates
(no slip on the pulley) is an additional fact and is kept.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..load import Scalar
from .energy import dot, material_velocity
from .kinematics import Reduction, reduce_constraints, time_derivative, vanishes
from .model import Model


@dataclass
class Contradiction:
    constraint: Scalar  # the student's constraint
    contact: str
    implied: str  # what the contacts give, as text

    @property
    def message(self) -> str:
        return (
            f"the constraint {self.constraint.text} does not follow from the contact "
            f"{self.contact!r}, which gives {self.implied}"
        )


def contact_constraints(model: Model) -> list[tuple[Scalar, sympy.Expr]]:
    """Velocity-level constraints implied by the declared contacts (identities dropped)."""
    identity = Reduction(model.coordinates)
    out = []
    for contact in model.scene.contacts:
        if contact.kind.text == "string":
            out.append((contact.name, sympy.expand(string_rate(model, identity, contact))))
            continue
        v = material_velocity(model, identity, contact.body.text, contact.at.text)
        if contact.other is not None:  # relative to the other body's point there
            w = material_velocity(model, identity, contact.other.text, contact.at.text)
            v = tuple(a - b for a, b in zip(v, w, strict=True))
        if contact.kind.text == "slider":
            parts = [dot(v, model.contact_normals[contact.name.text])]
        else:
            parts = list(v)
        out += [(contact.name, sympy.expand(p)) for p in parts if not vanishes(p)]
    return out


def string_rate(model: Model, identity: Reduction, contact) -> sympy.Expr:  # noqa: ANN001
    """d/dt of the two strand lengths of a string over a fixed pulley: Σ u·v = 0."""
    total = sympy.Integer(0)
    ends = [
        (contact.body.text, contact.at.text, contact.over[0]),
        (contact.other.text, contact.other_at.text, contact.over[1]),
    ]
    for i, (body, at, fixed) in enumerate(ends):
        d = tuple(p - q for p, q in zip(model.points[at], model.points[fixed.text], strict=True))
        length = model.string_lengths.get((contact.name.text, i), sympy.sqrt(dot(d, d)))
        total += dot(d, material_velocity(model, identity, body, at)) / length
    return sympy.together(total)


def checked_constraints(
    model: Model,
) -> tuple[list[tuple[Scalar, sympy.Expr]], list[Contradiction]]:
    """The constraints to use (the contacts' and the student's consistent ones) and the rest."""
    implied = contact_constraints(model)
    if not implied:
        return model.constraints, []
    by_contacts = reduce_constraints(implied, model.coordinates)
    related = set().union(*(_coordinates(model, e) for _, e in implied))
    kept, wrong = [], []
    for node, residual in model.constraints:
        velocity = any(
            sympy.Symbol(q + "'", real=True) in residual.free_symbols for q in model.coordinates
        )
        rate = residual if velocity else time_derivative(residual, model.coordinates)
        # a relation among coordinates the contacts do not tie is an additional fact
        if vanishes(by_contacts.reduce(rate)) or not _coordinates(model, residual) <= related:
            kept.append((node, residual))
        else:
            text = " and ".join(f"{sympy.sstr(e)} = 0" for _, e in implied)
            wrong.append(Contradiction(node, implied[0][0].text, text.replace("**", "^")))
    return kept + implied, wrong


def _coordinates(model: Model, expr: sympy.Expr) -> set[str]:
    names = {str(s).rstrip("'") for s in expr.free_symbols}
    return names & set(model.coordinates)
