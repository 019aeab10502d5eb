"""A rolling contact (no slip on a fixed or moving surface): the body's material point
at the contact is at rest (relative to the other body's there), v_C + ω × (r_P − r_C) = 0."""

from __future__ import annotations

import sympy

from ...scene import Contact
from ..kinematics import Reduction
from ..model import Model
from .relative import nonzero, relative_velocity


def constraints(model: Model, identity: Reduction, contact: Contact) -> list[sympy.Expr]:
    """Each component of the point's (relative) velocity is zero."""
    return nonzero(list(relative_velocity(model, identity, contact)))
