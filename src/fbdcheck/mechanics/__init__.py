"""The mechanics stage: kinematics, the Newton–Euler reference and DOF bookkeeping."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..load import InputInvalid
from .contacts import Contradiction, checked_constraints
from .dimensions import FORCE, TIME, DimensionMismatch, Dimensions
from .dof import DegreesOfFreedom, degrees_of_freedom
from .kinematics import Reduction, reduce_constraints, time_derivative
from .linearization import (
    at_rest,
    found_equilibrium,
    is_equilibrium,
    linearized_equation,
    linearized_reference,
    resting_forces,
)
from .model import ForceModel, Model, build_model
from .newton_euler import EquationKind, ReferenceEquation, reference_equations


@dataclass
class Mechanics:
    """Everything derived from the scene that the verdicts need."""

    model: Model
    reduction: Reduction
    reference: list[ReferenceEquation]
    dof: DegreesOfFreedom
    dimensions: Dimensions
    contradictions: list[Contradiction] = field(default_factory=list)  # student vs contacts

    @property
    def unknowns(self) -> list[sympy.Symbol]:
        """The unknowns of the reduced system: free accelerations, then unknown forces."""
        return self.reduction.free_accelerations + list(self.model.unknowns)


def finite_forces(model: Model, dimensions: Dimensions) -> list[ForceModel]:
    """The forces of an impact scene that are forces, not impulses: of the dimension of a
    force (N, from the units), or, unless the units make it an impulse, holding a gravity
    symbol and no unknown (a weight drawn as a force)."""
    from .mistakes import gravity_symbols  # (it builds on this package)

    gravity = gravity_symbols(model)
    out = []
    for f in model.forces:
        if f.kind not in ("applied", "reaction"):
            continue
        parts = [c for c in f.vector if c != 0]
        try:
            found = {dimensions.of(c) for c in parts}
        except DimensionMismatch:
            continue
        symbols = {s for c in parts for s in c.free_symbols}
        weight_like = bool(symbols & gravity) and not symbols & set(model.unknowns)
        if found == {FORCE} or (weight_like and found != {FORCE * TIME}):
            out.append(f)
    return out


def _equilibrium(model: Model, red: Reduction, reference: list[ReferenceEquation]) -> bool:
    """Whether the state to linearize about had to be found: the one stated (0 where not)
    is no equilibrium, and sympy finds one for the coordinates not stated."""
    assert model.linearize is not None
    free = red.free_positions
    state = {q: v for q, v in model.linearize.items() if q in free}
    if is_equilibrium(at_rest(reference, free, state), list(model.unknowns)):
        return False
    stated = {q: v for q, v in state.items() if q in (model.scene.linearize or {})}
    better = found_equilibrium(reference, free, stated, list(model.unknowns))
    if better is None:
        return False
    model.linearize = {**model.linearize, **better}
    return True


def derive(model: Model, partial: bool = False) -> Mechanics:
    """Reduce the constraints and derive the reference equations of a model. With
    ``partial`` (``build_model``), a unit that cannot be read is left out (its symbol of
    unknown dimension, its error among ``model.dropped``) instead of raising."""
    dimensions = Dimensions(model)
    if dimensions.errors and not partial:
        raise InputInvalid(dimensions.errors)
    model.dropped += dimensions.errors
    if model.impact is not None:  # over an instant a finite force gives no impulse
        model.finite_forces = finite_forces(model, dimensions)
        model.forces = [f for f in model.forces if f not in model.finite_forces]
    constraints, contradictions = checked_constraints(model)
    red = reduce_constraints(constraints, model.coordinates)
    reference = reference_equations(model, red)
    found = False
    if model.linearize is not None:  # linearize: the reference, and the student's equations
        found = _equilibrium(model, red, reference)
        resting = resting_forces(
            reference, red.free_positions, model.linearize, list(model.unknowns)
        )
        reference = linearized_reference(reference, model.linearize, resting)
        model.equations = [
            linearized_equation(p, model.linearize, resting) for p in model.equations
        ]
    dof = degrees_of_freedom(model, red, len(reference))
    if model.linearize is not None:
        where = ", ".join(f"{q} = {v}" for q, v in model.linearize.items())
        dof.linearized_about = where + (
            " (an equilibrium found from the equations)" if found else ""
        )
    return Mechanics(model, red, reference, dof, dimensions, contradictions)


__all__ = [
    "DegreesOfFreedom",
    "Dimensions",
    "EquationKind",
    "Mechanics",
    "Model",
    "Reduction",
    "ReferenceEquation",
    "build_model",
    "derive",
    "reduce_constraints",
    "time_derivative",
]
