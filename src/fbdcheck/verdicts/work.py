"""Working forces: which forces and couples do work on the motion (for energy feedback)."""

from __future__ import annotations

from ..mechanics.energy import nonconservative_power
from .references import PreparedReference


def working_forces(prepared: PreparedReference) -> list[str]:
    """Forces and couples whose power is not identically zero on the motion."""
    powers = nonconservative_power(prepared.mech.model, prepared.mech.reduction)
    return [name for name, p in powers if not prepared.tester.is_zero(p)]
