"""The quantities of Lagrange's equations as answers: T, V and the generalized forces.

``T`` is the kinetic energy Σ ½·m·v_C² + ½·ω·I_C·ω, ``V`` the potential energy of the
weights, the constant forces and couples and the springs (up to a constant), and
``Q_q`` the generalized force of coordinate q: Q_q = Σ F·∂r_P/∂q + Σ M·∂φ/∂q over the
forces and couples (free coordinates only; constraint forces that do no work drop out).
A student working by d/dt(∂T/∂q̇) − ∂T/∂q + ∂V/∂q = Q_q writes Q_q of the forces that
are not in V; one without V writes it of them all: both are right.

>>> from fbdcheck.expressions import Namespace
>>> ns = Namespace(coordinates={"theta"})
>>> is_lagrange_quantity("Q_theta", ns), is_lagrange_quantity("Q_x", ns)
(True, False)
"""

from __future__ import annotations

import functools

import sympy

from ..expressions import Namespace
from .energy import kinetic_energy, potential_energy
from .kinematics import Reduction
from .model import Model
from .symbols import coordinate_symbol
from .vectors import dot

ENERGIES = ("T", "V")


def is_lagrange_quantity(name: str, ns: Namespace) -> bool:
    """``T``, ``V`` or ``Q_<coordinate>``, where the scene does not declare the name."""
    if ns.symbol(name) is not None:
        return False
    return name in ENERGIES or (name.startswith("Q_") and name[2:] in ns.coordinates)


@functools.cache
def lagrange_symbol(name: str) -> sympy.Symbol:
    """The symbol a Lagrange quantity's answer stands for."""
    return sympy.Symbol(f"{name}")


def generalized_force(model: Model, red: Reduction, q: str) -> sympy.Expr:
    """Q_q of every force and couple: Σ F·∂r_P/∂q + Σ M·∂φ/∂q, in the free coordinates."""
    s = coordinate_symbol(q)
    total = sympy.Integer(0)
    for f in model.forces:
        position = tuple(red.reduce(c) for c in model.points[f.at])
        total += dot(f.vector, tuple(sympy.diff(c, s) for c in position))
    for c in model.couples:
        angle = model.bodies[c.body].angle
        if model.dimension == 2 and angle is not None and not isinstance(c.moment, tuple):
            total += c.moment * sympy.diff(red.reduce(angle), s)
    return red.reduce(total)


MAX_CHOICES = 3  # constant applied forces a student may keep out of V (2³ choices)


def lagrange_values(model: Model, red: Reduction, name: str) -> list[sympy.Expr]:
    """The right values of ``name``: T; V (up to a constant, so compared by its gradient),
    with or without the potential of each constant applied force (a student may count
    one in Q instead); Q_q of the forces outside such a V, or of all of them."""
    if name == "T":
        return [kinetic_energy(model, red)]
    potential = potential_energy(model, red)
    if potential is None:
        return [] if name == "V" else [generalized_force(model, red, name[2:])]
    choices = [potential]
    for subset in _subsets(_applied_potentials(model, red)):
        choices.append(potential - sum(subset, sympy.Integer(0)))
    if name == "V":
        return choices
    q = coordinate_symbol(name[2:])
    every = generalized_force(model, red, name[2:])
    return [every + sympy.diff(v, q) for v in choices] + [every]  # −∂V/∂q is V's part


def _applied_potentials(model: Model, red: Reduction) -> list[sympy.Expr]:
    """−F·r of each constant applied force (not a weight: its place is V)."""
    varying = {str(u) for u in model.unknowns} | set(model.coordinates)
    out = []
    for f in model.forces:
        names = {str(s).rstrip("'") for c in f.vector for s in c.free_symbols}
        if f.kind == "applied" and not names & varying:
            position = tuple(red.reduce(c) for c in model.points[f.at])
            out.append(-dot(f.vector, position))
    return out[:MAX_CHOICES]


def _subsets(items: list[sympy.Expr]) -> list[list[sympy.Expr]]:
    """Every non-empty subset, smallest first."""
    out: list[list[sympy.Expr]] = [[]]
    for item in items:
        out += [[*s, item] for s in out]
    return [s for s in out if s]


__all__ = [
    "ENERGIES",
    "generalized_force",
    "is_lagrange_quantity",
    "lagrange_symbol",
    "lagrange_values",
]
