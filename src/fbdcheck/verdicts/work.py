"""Working forces: which forces and couples do work on the motion (for energy feedback)."""

from __future__ import annotations

import sympy

from ..mechanics.energy import nonconservative_power
from .references import PreparedReference


def working_forces(prepared: PreparedReference) -> list[str]:
    """Forces and couples whose power is not identically zero on the motion. Those that
    share an unknown are one group, and a group whose powers cancel does no work: a rope's
    tension T1 pulling the block up and the pulley's rim down (T1·y1' + T1·R·θ' = 0 with
    y1 = −R·θ), drawn as two forces."""
    tester, unknowns = prepared.tester, set(prepared.unknowns)
    groups: list[tuple[list[tuple[str, sympy.Expr]], set[sympy.Symbol]]] = []
    powers = nonconservative_power(prepared.mech.model, prepared.mech.reduction)
    for name, power in powers:
        shared = power.free_symbols & unknowns
        joined = [g for g in groups if g[1] & shared]
        members, symbols = [(name, power)], set(shared)
        for g in joined:
            members, symbols = g[0] + members, g[1] | symbols
            groups.remove(g)
        groups.append((members, symbols))
    order = {name: i for i, (name, _) in enumerate(powers)}
    working = [
        name
        for members, _ in groups
        if not tester.is_zero(sympy.Add(*(p for _, p in members)))
        for name, p in members
        if not tester.is_zero(p)
    ]
    return sorted(working, key=order.__getitem__)
