"""Contacts as kinematic facts: the constraints a contact implies, from the geometry.

A rolling contact or a pin says the body's material point there is at rest:
v_C + ω × (r_P − r_C) = 0, each component a velocity-level constraint. A slider
says it has no velocity along the surface normal; an inextensible string over
a fixed pulley, that its two strands' lengths change by opposite amounts. The
student's constraints among the coordinates the contacts relate are checked
against these: ``y = -r*theta`` for a yo-yo whose contact gives
``y' = r*theta'`` is flagged, and not used. A constraint on other coordinates
(no slip on the pulley) is an additional fact and is kept.

Each kind of :class:`~fbdcheck.scene.ContactKind` has its module here, named after
it (``rolling.py`` for ``rolling``), whose ``constraints`` function
:data:`CONSTRAINTS` registers under the kind.

>>> from fbdcheck.scene import ContactKind
>>> set(CONSTRAINTS) == set(ContactKind)
True
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from importlib import import_module

import sympy

from ...load import Scalar
from ...scene import Contact, ContactKind
from ..kinematics import Reduction, reduce_constraints, time_derivative, vanishes
from ..model import Model
from ..symbols import coordinate_symbol

ConstraintRule = Callable[[Model, Reduction, Contact], list[sympy.Expr]]

CONSTRAINTS: dict[ContactKind, ConstraintRule] = {
    kind: import_module(f"{__name__}.{kind.value}").constraints for kind in ContactKind
}
"""Each contact kind's constraint function: its velocity-level constraints, given the
model, the identity reduction and the contact (from the module named after the kind)."""


@dataclass
class Contradiction:
    """A student's constraint that does not follow from the declared contacts."""

    constraint: Scalar  # the student's constraint
    contact: str
    implied: str  # what the contacts give, as text

    @property
    def message(self) -> str:
        """The sentence the report shows."""
        return (
            f"the constraint {self.constraint.text} does not follow from the contact "
            f"{self.contact!r}, which gives {self.implied}"
        )


def contact_constraints(model: Model) -> list[tuple[Scalar, sympy.Expr]]:
    """Velocity-level constraints implied by the declared contacts (identities dropped)."""
    identity = Reduction(model.coordinates)
    out = []
    for contact in model.scene.contacts:
        rule = CONSTRAINTS[ContactKind(contact.kind.text)]
        out += [(contact.name, e) for e in rule(model, identity, contact)]
    return out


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
        velocity = any(coordinate_symbol(q, 1) in residual.free_symbols for q in model.coordinates)
        rate = residual if velocity else time_derivative(residual, model.coordinates)
        # a relation among coordinates the contacts do not tie is an additional fact
        if vanishes(by_contacts.reduce(rate)) or not _coordinates(model, residual) <= related:
            kept.append((node, residual))
        else:
            text = " and ".join(f"{sympy.sstr(e)} = 0" for _, e in implied)
            wrong.append(Contradiction(node, implied[0][0].text, text.replace("**", "^")))
    return kept + implied, wrong


def _coordinates(model: Model, expr: sympy.Expr) -> set[str]:
    """The coordinates ``expr`` depends on (directly or through their rates)."""
    names = {str(s).rstrip("'") for s in expr.free_symbols}
    return names & set(model.coordinates)
