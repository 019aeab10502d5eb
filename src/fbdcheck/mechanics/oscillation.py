"""The quantities of a small oscillation, as answers of a ``linearize:`` problem.

``omega_n`` (the natural frequency), ``period`` (2π/ω_n) and ``zeta`` (the damping
ratio) of a single degree of freedom; ``omega_1``, ``omega_2`` ... (natural frequencies)
of several, and the entries ``M_ij`` and ``K_ij`` of the mass and stiffness matrices
(M = ∂²T/∂q̇², K = ∂²V/∂q² at the equilibrium, in the order of ``coordinates:``).
They are names only where the scene does not declare them itself.

>>> from fbdcheck.expressions import Namespace
>>> is_oscillation_quantity("omega_n", Namespace()), is_oscillation_quantity("omega_3", Namespace())
(True, True)
>>> is_oscillation_quantity("omega_n", Namespace(given={"omega_n"}))
False
"""

from __future__ import annotations

import functools
import re

import sympy

from ..expressions import Namespace

SINGLE = ("omega_n", "period", "zeta")
_MODE = re.compile(r"omega_[1-9]")
MATRIX = re.compile(r"([MK])_([1-9])([1-9])")  # an entry of the mass or stiffness matrix


def is_oscillation_quantity(name: str, ns: Namespace) -> bool:
    """Whether ``name`` is an oscillation quantity here (not a name the scene declares)."""
    known = name in SINGLE or _MODE.fullmatch(name) or MATRIX.fullmatch(name)
    return bool(known) and ns.symbol(name) is None


@functools.cache
def oscillation_symbol(name: str) -> sympy.Symbol:
    """The symbol an oscillation quantity's answer stands for (positive)."""
    return sympy.Symbol(f"{name}", positive=True)


__all__ = ["MATRIX", "SINGLE", "is_oscillation_quantity", "oscillation_symbol"]
