"""An inextensible string over a fixed pulley: its two strands, from a point on each
body to the fixed point where it leaves the pulley, change length by opposite amounts."""

from __future__ import annotations

import sympy

from ...scene import Contact
from ..energy import material_velocity
from ..kinematics import Reduction
from ..model import Model
from ..vectors import dot


def constraints(model: Model, identity: Reduction, contact: Contact) -> list[sympy.Expr]:
    """The rate of the total length, expanded (kept even if it vanishes)."""
    return [sympy.expand(string_rate(model, identity, contact))]


def string_rate(model: Model, identity: Reduction, contact: Contact) -> sympy.Expr:
    """d/dt of the two strand lengths of a string over a fixed pulley: Σ u·v = 0."""
    total = sympy.Integer(0)
    other, other_at, over = contact.other, contact.other_at, contact.over
    assert other is not None and other_at is not None and over is not None  # a string's ends
    ends = [
        (contact.body.text, contact.at.text, over[0]),
        (other.text, other_at.text, over[1]),
    ]
    for i, (body, at, fixed) in enumerate(ends):
        d = tuple(p - q for p, q in zip(model.points[at], model.points[fixed.text], strict=True))
        length = model.string_lengths.get((contact.name.text, i), sympy.sqrt(dot(d, d)))
        total += dot(d, material_velocity(model, identity, body, at)) / length
    return sympy.together(total)
