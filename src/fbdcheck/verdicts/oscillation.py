"""Answers about a small oscillation: the natural frequency, the period, the damping
ratio, the natural frequencies of several degrees of freedom (``linearize:`` problems).

The linearized reference is solved for each free acceleration, q̈ = −A·q − B·q̇ (+ a
constant when the state is no equilibrium). One degree of freedom: ω_n² = A and
2·ζ·ω_n = B. Several: each ω_i² is a root of det(A − ω²·I) = 0. A student's answer is
compared exactly through these relations (squares, so ``sqrt`` needs no sign choice),
and must be positive.

>>> import sympy
>>> g, L = sympy.symbols("g L", positive=True)
>>> relation("omega_n", sympy.sqrt(3 * g / (2 * L)), [[3 * g / (2 * L)]], [[0]])
0
"""

from __future__ import annotations

from collections.abc import Callable

import sympy

from ..mechanics import Model, Reduction
from ..mechanics.energy import kinetic_energy, potential_energy
from ..mechanics.oscillation import MATRIX, SINGLE
from ..mechanics.symbols import TIME_SYMBOL, coordinate_symbol


def stiffness_and_damping(
    solve: Callable[[sympy.Expr], sympy.Expr | None],
    coordinates: list[str],
    equilibrium: dict[str, sympy.Expr],
) -> tuple[list[list[sympy.Expr]], list[list[sympy.Expr]]] | str:
    """A and B of q̈ = −A·(q − q0) − B·q̇, from each acceleration solved from the reference;
    or why they cannot be had (an acceleration not determined, not an equilibrium)."""
    a, b = [], []
    positions = [coordinate_symbol(q) for q in coordinates]
    rates = [coordinate_symbol(q, 1) for q in coordinates]
    at_rest = {
        p: equilibrium.get(q, sympy.Integer(0)) for q, p in zip(coordinates, positions, strict=True)
    }
    at_rest |= dict.fromkeys(rates, sympy.Integer(0))
    for q in coordinates:
        value = solve(coordinate_symbol(q, 2))
        if value is None:
            return f"the linearized equations do not determine {q}''"
        there = sympy.expand(value.xreplace(at_rest))
        if there != 0 and not driven(there, value, [*positions, *rates]):
            return f"the state linearized about is not an equilibrium: {q}'' = {value} there"
        a.append([sympy.expand(-sympy.diff(value, p)) for p in positions])
        b.append([sympy.expand(-sympy.diff(value, r)) for r in rates])
    return a, b


def driven(there: sympy.Expr, value: sympy.Expr, state: list[sympy.Symbol]) -> bool:
    """Whether what is left of an acceleration at the equilibrium is a forcing of time alone
    (``F0*cos(Omega*t)/m``: every term of it holds t, and it adds to the motion, changing no
    coefficient of the state): then the free oscillation's ω_n, ζ and period are asked for,
    as of a driven spring-mass-damper. A new student's driven oscillator was undecided."""
    if not all(TIME_SYMBOL in t.free_symbols for t in sympy.Add.make_args(there)):
        return False
    rate = sympy.diff(value, TIME_SYMBOL)
    return all(sympy.expand(sympy.diff(rate, s)) == 0 for s in state)


def relation(
    name: str, value: sympy.Expr, a: list[list[sympy.Expr]], b: list[list[sympy.Expr]]
) -> sympy.Expr:
    """What must vanish for ``name = value`` to be right (see the module's relations)."""
    if name in SINGLE:
        stiffness, damping = a[0][0], b[0][0]
        if name == "omega_n":
            return value**2 - stiffness
        if name == "period":
            return (2 * sympy.pi / value) ** 2 - stiffness
        return 4 * value**2 * stiffness - damping**2  # zeta
    square = value**2
    matrix = sympy.Matrix(a) - square * sympy.eye(len(a))
    return matrix.det(method="berkowitz")


def expected_oscillation(
    name: str, a: list[list[sympy.Expr]], b: list[list[sympy.Expr]], given: dict | None = None
) -> sympy.Expr | None:
    """The expected value, for the message: the natural frequencies of two degrees of
    freedom in order (at the ``given`` values, where the problem states them), by the
    quadratic formula (none beyond two)."""
    if name not in SINGLE:
        if len(a) != 2:
            return None
        w2 = sympy.Symbol("w2", positive=True)
        roots = list(sympy.roots(sympy.Poly(relation(name, sympy.sqrt(w2), a, b), w2)))
        sample = generic_sample({s for r in roots for s in r.free_symbols}, given)
        ordered = sorted(roots, key=lambda r: complex(r.xreplace(sample)).real)
        index = int(name.split("_")[1]) - 1
        return sympy.sqrt(ordered[index]) if index < len(ordered) else None
    omega = sympy.sqrt(a[0][0])
    if name == "omega_n":
        return omega
    if name == "period":
        return 2 * sympy.pi / omega
    return b[0][0] / (2 * omega)


def matrix_entry(model: Model, red: Reduction, name: str) -> sympy.Expr | str:
    """``M_ij`` = ∂²T/∂q̇_i∂q̇_j or ``K_ij`` = ∂²V/∂q_i∂q_j at the equilibrium, the
    coordinates in the order of ``coordinates:`` (free ones only); or why not."""
    found = MATRIX.fullmatch(name)
    assert found is not None and model.linearize is not None
    which, i, j = found.group(1), int(found.group(2)) - 1, int(found.group(3)) - 1
    free = red.free_positions
    if max(i, j) >= len(free):
        return f"{name}: the oscillation has {len(free)} degree(s) of freedom"
    at = {coordinate_symbol(q): model.linearize.get(q, sympy.Integer(0)) for q in free}
    at |= {coordinate_symbol(q, 1): sympy.Integer(0) for q in free}
    if which == "M":
        rates = [coordinate_symbol(q, 1) for q in (free[i], free[j])]
        return sympy.diff(kinetic_energy(model, red), *rates).xreplace(at)
    potential = potential_energy(model, red)
    if potential is None:
        return "the potential energy cannot be written here"
    return sympy.diff(potential, coordinate_symbol(free[i]), coordinate_symbol(free[j])).xreplace(
        at
    )


def generic_sample(symbols: set, given: dict | None = None) -> dict:
    """The ``given`` values of ``symbols`` where the problem states them (the order of the
    frequencies is theirs there), distinct primes (5, 7, 11 ...) for the rest: positive,
    and generic enough to order the natural frequencies by."""
    given = given or {}
    rest = sorted((s for s in symbols if s not in given), key=str)
    return {s: given[s] for s in symbols if s in given} | {
        s: sympy.prime(i + 3) for i, s in enumerate(rest)
    }


def numbered_as(
    name: str,
    value: sympy.Expr,
    a: list[list[sympy.Expr]],
    given: dict | None = None,
    tolerance: float = 1e-9,
) -> bool:
    """Whether ``value`` (already a natural frequency) is the one ``name`` numbers, counting
    from the lowest — at the given values and a generic sample of the other quantities, in
    floating point (the frequency itself was checked exactly; only its place in the order
    is compared), to a relative ``tolerance``."""
    matrix = sympy.Matrix(a)
    sample = generic_sample(matrix.free_symbols | value.free_symbols, given)
    w2 = sympy.Symbol("w2")
    squares = sorted(
        complex(r).real
        for r in sympy.Poly((matrix.xreplace(sample) - w2 * sympy.eye(len(a))).det(), w2).nroots()
    )
    k = int(name.split("_")[1]) - 1
    mine = float((value**2).xreplace(sample))
    return k < len(squares) and abs(mine - squares[k]) <= tolerance * max(1.0, abs(squares[k]))


def inertia_slip(
    model: Model,
    red: Reduction,
    value: sympy.Expr,
    stiffness: sympy.Expr,
    name: str,
    is_zero: Callable[[sympy.Expr], bool],
) -> str:
    """Why a wrong ω_n (or period) of one degree of freedom is what it is, if it is the
    right stiffness over a mass with a part of the kinetic energy left out: the bodies'
    own rotation (I_C forgotten: point masses) or their centres' motion (I_C used where
    I about the pivot was meant: the parallel-axis term forgotten)."""
    q = red.free_positions[0]
    rate = coordinate_symbol(q, 1)
    at = {coordinate_symbol(q): (model.linearize or {}).get(q, sympy.Integer(0))}
    whole = sympy.diff(kinetic_energy(model, red), rate, 2).xreplace(at)
    parts = {
        "translation": kinetic_energy(model, red, rotation=False),
        "rotation": kinetic_energy(model, red, translation=False),
    }
    square = (2 * sympy.pi / value) ** 2 if name == "period" else value**2
    slips = {
        "rotation": "the moment of inertia about the centre of mass was used where the one "
        "about the pivot belongs (I_O = I_C + m·d²)",
        "translation": "the bodies' own moments of inertia I_C were left out",
    }
    for kept, why in slips.items():  # the mass of one part of T only
        mass = sympy.diff(parts[kept], rate, 2).xreplace(at)
        if mass != 0 and is_zero(square - stiffness * whole / mass):
            return f"this is what you get if {why}"
    return ""


def precondition(name: str, a: list[list[sympy.Expr]], b: list[list[sympy.Expr]]) -> str:
    """Why ``name`` cannot be asked of this oscillation (empty: it can)."""
    if name in SINGLE and len(a) != 1:
        return f"{name} is for one degree of freedom; with {len(a)} ask omega_1, omega_2 ..."
    if name not in SINGLE and int(name.split("_")[1]) > len(a):
        return f"{name}: the oscillation has {len(a)} natural frequencies"
    if name in SINGLE and a[0][0].is_nonpositive:
        return f"the equilibrium is not stable (ω² = {a[0][0]}): there is no oscillation"
    return ""


__all__ = [
    "expected_oscillation",
    "inertia_slip",
    "matrix_entry",
    "numbered_as",
    "precondition",
    "relation",
    "stiffness_and_damping",
]
