"""Degrees of freedom, unknowns and equations — the bookkeeping of TABLE 1 and §5."""

from __future__ import annotations

from dataclasses import dataclass, field

from .kinematics import Reduction
from .model import Model
from .symbols import coordinate_symbol


@dataclass
class DegreesOfFreedom:
    """DOF = coordinates − independent constraints; unknowns = q'' + unknown forces."""

    coordinates: int
    constraints: int
    dof: int
    unknowns: list[str]
    newton_euler: int  # reference equations from ΣF and ΣM
    equations_needed: int  # unknowns the dynamics must fix once constraints are used
    statics: bool = False  # no coordinates: every body in equilibrium (or, with impact, an instant)
    impact: bool = False  # impulse and momentum over an impact
    indeterminate: list[str] = field(default_factory=list)  # statics: what equilibrium leaves free
    zero_force: list[str] = field(default_factory=list)  # members whose force equilibrium makes 0
    linearized_about: str = ""  # linearize: the equilibrium, and whether it was found
    restitution: int = 0  # impact: the restitution relations among the reference equations
    asked: list[str] | None = None  # find: the unknowns asked for (None: every unknown)

    @property
    def equations_available(self) -> int:
        return self.newton_euler + self.constraints

    @property
    def squares_away(self) -> bool:
        """The diagram has as many equations as unknowns (notes §5)."""
        return self.equations_available == len(self.unknowns)

    @property
    def kind(self) -> str:
        """What the reference equations are, counted: ``3 Newton–Euler``, ``8 equilibrium``,
        ``2 impulse–momentum + 1 restitution`` (a restitution relation is no impulse)."""
        if self.impact and self.restitution:
            impulses = self.newton_euler - self.restitution
            return f"{impulses} impulse–momentum + {self.restitution} restitution"
        if self.impact:
            return f"{self.newton_euler} impulse–momentum"
        return f"{self.newton_euler} {'equilibrium' if self.statics else 'Newton–Euler'}"

    @property
    def wanted(self) -> str:
        """What the student writes: ``equations of motion``, of equilibrium or of impulse."""
        if self.impact and self.restitution:
            return "impulse–momentum and restitution equations"
        if self.impact:
            return "impulse–momentum equations"
        return "equilibrium equations" if self.statics else "equations of motion"

    @property
    def needed(self) -> str:
        """What the student must write, in words: ``8 independent equilibrium equations``,
        or with ``find:`` the equations that determine what it asks for (as few as that
        takes: a method of sections needs three, not every joint's).

        >>> d = DegreesOfFreedom(0, 0, 0, ["F1", "F2"], 2, 2, statics=True, asked=["F1"])
        >>> d.needed
        'independent equilibrium equations that determine F1 (find:)'
        """
        if self.asked is None:
            return f"{self.equations_needed} independent {self.wanted}"
        if not self.asked:
            return "no unknown to determine (find: [])"
        return f"independent {self.wanted} that determine {', '.join(self.asked)} (find:)"


def degrees_of_freedom(model: Model, red: Reduction, newton_euler: int) -> DegreesOfFreedom:
    """Count coordinates, constraints and unknowns of a scene.

    A disk rolling without slipping (x, theta; x = R*theta; unknowns N, F) has
    1 DOF, 4 unknowns (x'', theta'', N, F) and 3 + 1 equations: it squares away.
    """
    accelerations = [str(coordinate_symbol(q, 2)) for q in model.coordinates]
    unknowns = accelerations + [str(u) for u in model.unknowns]
    constraints = red.independent_constraints
    return DegreesOfFreedom(
        coordinates=len(model.coordinates),
        constraints=constraints,
        dof=len(model.coordinates) - constraints,
        unknowns=unknowns,
        newton_euler=newton_euler,
        equations_needed=len(unknowns) - constraints,
        statics=not model.coordinates and model.impact is None,
        impact=model.impact is not None,
        restitution=len(model.restitution) if model.impact is not None else 0,
        asked=None if model.scene.find is None else [s.text for s in model.scene.find],
    )
