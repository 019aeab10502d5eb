"""The reference equations of one scene, prepared for the rank tests of a mode.

Preparing an expression reduces it to the free coordinates (through the
constraints and any generalized speeds), evaluates it at the problem's instant
(and, on request, at the given values) and clears denominators that contain
unknowns. The prepared reference rows, and one :class:`RankTester` per
(values, instant, mode), are made once per scene and shared by every verdict.
"""

from __future__ import annotations

import functools

import sympy

from ..expressions import as_expr, first_node, symbols_in
from ..load import InputInvalid
from ..mechanics import Mechanics
from ..mechanics.symbols import coordinate_symbol
from .engine import Backend, FloatBackend, Membership, ModularBackend, RankTester
from .locations import Location, locations, substitution
from .modes import DEFAULT_MODE, MODES  # the registry of --check modes


def unknown_points(mech: Mechanics) -> dict[sympy.Symbol, Location]:
    """The unknowns in the positions of points that the reference holds only as N·x."""
    components = [as_expr(c) for point in mech.model.points.values() for c in point]
    placed = {s for c in components for s in symbols_in(c, mech.model.symbols)}
    candidates = placed & set(mech.model.unknowns)
    if not candidates:
        return {}
    return locations([r.residual for r in mech.reference], mech.unknowns, candidates)


def clear_denominators(
    expr: sympy.Expr, unknowns: list[sympy.Symbol], clean: set[sympy.Basic] | None = None
) -> tuple[sympy.Expr, list[str]]:
    """``m*g*cos(beta)/N - 1`` -> ``m*g*cos(beta) - N``, noting the assumption ``N ≠ 0``.
    ``clean``: subexpressions known to have no unknown in a denominator (for these unknowns)."""
    u = set(unknowns)
    if not divides_by_unknowns(expr, u, clean):
        return expr, []
    numerator, denominator = sympy.fraction(sympy.together(expr))
    assumptions = [
        f"{sympy.sstr(d)} ≠ 0" for d in sympy.Mul.make_args(denominator) if d.free_symbols & u
    ]
    return sympy.expand(numerator) if numerator.is_Add else numerator, assumptions


def divides_by_unknowns(
    expr: sympy.Expr, unknowns: set[sympy.Symbol], clean: set[sympy.Basic] | None = None
) -> bool:
    """Whether an unknown is in a denominator (a negative power) somewhere in ``expr``; a
    subexpression shared by many terms is looked at once, and none of ``clean`` (which gains
    those of an expression found clean: the equations of a file share their terms).

    >>> x, N = sympy.symbols("x N")
    >>> divides_by_unknowns(x + 1 / (2 + N), {N}), divides_by_unknowns(N / x, {N})
    (True, False)
    """

    def dividing(e: sympy.Basic) -> bool:
        return bool(e.is_Pow and e.exp.is_negative) and not unknowns.isdisjoint(e.base.free_symbols)

    return first_node(expr, dividing, set() if clean is None else clean) is not None


def at_state(expr: sympy.Expr, state: dict[sympy.Symbol, sympy.Expr]) -> sympy.Expr:
    """``expr`` at a state, keeping ``sin(pi/5)`` as it is: sympy would write it as the nested
    radical ``sqrt(5/8 - sqrt(5)/8)``, whose branch the field cannot know, while the field
    evaluates the sine of a rational multiple of π exactly (a root of unity)."""
    kept = {
        f: f.func(f.args[0].xreplace(state), evaluate=False)
        for f in expr.atoms(sympy.sin, sympy.cos, sympy.tan, sympy.exp)
        if f.args[0].free_symbols & state.keys()
    }
    return expr.xreplace(kept).xreplace(state)


def checked_mode(mode: str) -> str:
    """``mode`` if it is one of the registered :data:`MODES`; else ``ValueError``."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}; expected one of {', '.join(MODES)}")
    return mode


def checked_instant(mech: Mechanics) -> dict[sympy.Symbol, sympy.Expr]:
    """The instant, after checking that it (and any initial state) fixes free coordinates."""
    model, red = mech.model, mech.reduction
    errors = []
    for key, _ in [*model.scene.instant, *model.scene.initial]:
        if coordinate_symbol(key.text.rstrip("'"), key.text.count("'")) in red.substitutions:
            errors.append(
                key.error(
                    f"{key.text} is fixed by a constraint; give the state in the free "
                    f"coordinates ({', '.join(red.free_positions)})"
                )
            )
    if errors:
        raise InputInvalid(errors)
    return model.instant


def backend_for(mech: Mechanics, mode: str) -> Backend:
    """Field arithmetic for ``exact`` and ``proof``; float64 (at given values) for ``fast``."""
    if mode == "fast":
        values = mech.model.given_values
        return FloatBackend({k: float(v) for k, v in values.items() if v.is_number})
    return ModularBackend()


class PreparedReference:
    """The reference rows of one scene (Newton–Euler, then implicit constraints), prepared.

    ``tester`` is the rank test in the scene's own mode, at the instant and
    without given values; :meth:`tester_for` makes (once) the others.
    """

    def __init__(self, mech: Mechanics, seed: str = "0", mode: str = DEFAULT_MODE):
        self.mech = mech
        self.mode = checked_mode(mode)
        self.seed = seed
        self.locations = unknown_points(mech)  # x -> (P = N·x, N): linear in P
        self._moved = substitution(self.locations)
        self.unknowns = [self.locations[u][0] if u in self.locations else u for u in mech.unknowns]
        self.instant = checked_instant(mech)
        self._testers: dict[tuple[bool, bool, str], RankTester] = {}
        self._clean: set[sympy.Basic] = set()  # no unknown in a denominator (clear_denominators)
        self.tester = self.tester_for()
        self.reference = [row.expr for row in self.tester.reference]

    CONTRADICTORY = (
        "the diagram's own equations contradict each other (more independent equations "
        "than unknowns), so an equation that is not one of them cannot be judged"
    )

    @functools.cached_property
    def contradictory(self) -> bool:
        """The scene's own equations contradict each other (:meth:`RankTester.contradictory`):
        no equation can be judged against them."""
        # in general, not at an instant: a singular configuration there is reported as such
        return self.tester_for(instant=False).contradictory()

    @property
    def newton_euler(self) -> int:
        """How many reference rows are Newton–Euler equations (the rest: constraints)."""
        return len(self.mech.reference)

    @functools.cached_property
    def labels(self) -> list[str]:
        """A label per reference row: the equation, or the constraint differentiated (made
        once: every equation's feedback names the rows)."""
        out = [r.label for r in self.mech.reference]
        students = {id(c) for c in self.mech.model.scene.constraints}
        for i, _ in self.mech.reduction.implicit:
            source = self.mech.reduction.sources[i]
            what = "constraint" if id(source) in students else "contact"
            out.append(f"{what} {source.text!r}, differentiated")
        return out

    def in_coordinates(self, expr: sympy.Expr) -> sympy.Expr:
        """A student's expression with its generalized speeds (and their rates) written in
        the coordinates' rates: ``w1`` is ``ψ'·sin θ·sin φ + θ'·cos φ``, no constant, so
        its time derivative and its value at ``initial:`` are those of that expression."""
        speeds = self.mech.model.speeds
        return expr.xreplace(speeds) if speeds else expr

    def prepare(
        self, expr: sympy.Expr, values: bool = False, instant: bool = True
    ) -> tuple[sympy.Expr, list[str]]:
        """Reduce to free coordinates, apply the instant (and given values), clear denominators."""
        expr = self.in_coordinates(expr)  # generalized speeds -> coordinate rates
        if self._moved:  # an unknown point of application x -> P/N (verdicts.locations)
            expr = expr.xreplace(self._moved)
        e = self.mech.reduction.reduce(expr)
        if instant and self.instant:
            e = at_state(e, self.instant)
        if values and self.mech.model.given_values:
            e = e.xreplace(self.mech.model.given_values)
        return clear_denominators(e, self.unknowns, self._clean)

    def tester_for(
        self, values: bool = False, instant: bool = True, mode: str | None = None
    ) -> RankTester:
        """The rank test of the reference, with or without given values and the instant
        (one test for both when the scene states no instant)."""
        instant = instant and bool(self.instant)
        key = (values, instant, mode or self.mode)
        if key not in self._testers:
            exprs = [r.residual for r in self.mech.reference]
            exprs += [e for _, e in self.mech.reduction.implicit]
            prepared = [self.prepare(e, values, instant)[0] for e in exprs]
            backend = backend_for(self.mech, mode or self.mode)
            self._testers[key] = RankTester(prepared, self.unknowns, self.seed, backend)
        return self._testers[key]

    def membership(
        self,
        residual: sympy.Expr,
        values: bool = False,
        instant: bool = True,
        mode: str | None = None,
    ) -> Membership:
        """Whether ``residual`` lies in the span of the reference so prepared."""
        tester = self.tester_for(values, instant, mode)
        return tester.membership(tester.row(self.prepare(residual, values, instant)[0]))

    def backend(self, mode: str) -> Backend:
        """The arithmetic of ``mode`` for this scene."""
        return backend_for(self.mech, mode)

    @property
    def accelerations(self) -> list[sympy.Symbol]:
        """The accelerations of all coordinates, free or not (and rates of generalized speeds)."""
        speeds = [s for s in self.mech.model.speeds if str(s).endswith("'")]
        return [coordinate_symbol(q, 2) for q in self.mech.model.coordinates] + speeds

    def is_kinematic(self, expr: sympy.Expr) -> bool:
        """No unknown force and no acceleration: a relation among coordinates and rates (in
        statics, with no coordinates, there is none: such an equation relates givens only)."""
        if not self.mech.model.coordinates:
            return False
        unknowns, states = self._kinematic_symbols
        present = symbols_in(expr, self.mech.model.symbols)  # the file's one memo
        return present.isdisjoint(unknowns) and not present.isdisjoint(states)

    @functools.cached_property
    def _kinematic_symbols(self) -> tuple[set[sympy.Symbol], set[sympy.Symbol]]:
        """The unknowns with the accelerations, and the states (coordinates, rates, speeds:
        an equation of the given quantities alone is no kinematic one)."""
        model = self.mech.model
        states = {coordinate_symbol(q, k) for q in model.coordinates for k in (0, 1)}
        return set(self.accelerations) | set(model.unknowns), states | set(model.speeds)

    def is_identity(self, expr: sympy.Expr) -> bool:
        """Whether an expression in the scene's coordinates vanishes on the motion."""
        return self.tester.is_zero(self.prepare(expr, instant=False)[0])
