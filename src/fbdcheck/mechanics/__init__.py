"""Stage 4: kinematics, the Newton–Euler reference and DOF bookkeeping."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from .dof import DegreesOfFreedom, degrees_of_freedom
from .kinematics import Reduction, reduce_constraints, time_derivative
from .model import Model, build_model
from .newton_euler import ReferenceEquation, reference_equations


@dataclass
class Mechanics:
    """Everything derived from the scene that the verdicts need."""

    model: Model
    reduction: Reduction
    reference: list[ReferenceEquation]
    dof: DegreesOfFreedom

    @property
    def unknowns(self) -> list[sympy.Symbol]:
        """The unknowns of the reduced system: free accelerations, then unknown forces."""
        return self.reduction.free_accelerations + list(self.model.unknowns)


def derive(model: Model) -> Mechanics:
    """Reduce the constraints and derive the reference equations of a model."""
    red = reduce_constraints(model.constraints, model.coordinates)
    reference = reference_equations(model, red)
    return Mechanics(model, red, reference, degrees_of_freedom(model, red, len(reference)))


__all__ = [
    "DegreesOfFreedom",
    "Mechanics",
    "Model",
    "Reduction",
    "ReferenceEquation",
    "build_model",
    "derive",
    "reduce_constraints",
    "time_derivative",
]
