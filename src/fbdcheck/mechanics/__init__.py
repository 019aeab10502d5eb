"""The mechanics stage: kinematics, the Newton–Euler reference and DOF bookkeeping."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..load import InputInvalid
from .contacts import Contradiction, checked_constraints
from .dimensions import Dimensions
from .dof import DegreesOfFreedom, degrees_of_freedom
from .kinematics import Reduction, reduce_constraints, time_derivative
from .linearization import linearized_equation, linearized_reference
from .model import Model, build_model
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


def derive(model: Model, partial: bool = False) -> Mechanics:
    """Reduce the constraints and derive the reference equations of a model. With
    ``partial`` (``build_model``), a unit that cannot be read is left out (its symbol of
    unknown dimension, its error among ``model.dropped``) instead of raising."""
    dimensions = Dimensions(model)
    if dimensions.errors and not partial:
        raise InputInvalid(dimensions.errors)
    model.dropped += dimensions.errors
    constraints, contradictions = checked_constraints(model)
    red = reduce_constraints(constraints, model.coordinates)
    reference = reference_equations(model, red)
    if model.linearize is not None:  # linearize: the reference, and the student's equations
        reference = linearized_reference(reference, model.linearize)
        model.equations = [linearized_equation(p, model.linearize) for p in model.equations]
    dof = degrees_of_freedom(model, red, len(reference))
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
