"""The velocity a point contact constrains: the body's material point at the contact,
relative to the other body's material point there (``between``), or absolute."""

from __future__ import annotations

import sympy

from ...scene import Contact
from ..energy import material_velocity
from ..kinematics import Reduction, vanishes
from ..model import Model


def relative_velocity(
    model: Model, identity: Reduction, contact: Contact
) -> tuple[sympy.Expr, ...]:
    """v_P of ``contact.body`` minus v_P of ``contact.other`` (if any), at ``contact.at``."""
    v = material_velocity(model, identity, contact.body.text, contact.at.text)
    if contact.other is not None:  # relative to the other body's point there
        w = material_velocity(model, identity, contact.other.text, contact.at.text)
        v = tuple(a - b for a, b in zip(v, w, strict=True))
    return v


def nonzero(parts: list[sympy.Expr]) -> list[sympy.Expr]:
    """The parts, expanded, that are not identically zero."""
    return [sympy.expand(p) for p in parts if not vanishes(p)]
