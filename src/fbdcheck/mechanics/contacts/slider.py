"""A slider: the body's material point at the contact has no velocity along the
surface normal (relative to the other body's point there); along the surface it is free."""

from __future__ import annotations

import sympy

from ...scene import Contact
from ..kinematics import Reduction
from ..model import Model
from ..vectors import dot
from .relative import nonzero, relative_velocity


def constraints(model: Model, identity: Reduction, contact: Contact) -> list[sympy.Expr]:
    """The point's (relative) velocity along ``normal`` is zero."""
    v = relative_velocity(model, identity, contact)
    return nonzero([dot(v, model.contact_normals[contact.name.text])])
