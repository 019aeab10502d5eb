"""Newton's third law for bodies drawn separately.

Two forces declared one per body, at the same point, sharing unknown
components are the two sides of one interaction: they must be equal and
opposite. (A force declared with ``between:`` is opposite by construction.)
"""

from __future__ import annotations

import sympy

from .kinematics import vanishes
from .model import ForceModel, Model


def third_law_mismatches(model: Model) -> list[str]:
    """A sentence for each pair of interaction forces that is not equal and opposite."""
    unknowns = set(model.unknowns)
    applied = [f for f in model.forces if f.kind == "applied"]
    out = []
    for i, a in enumerate(applied):
        for b in applied[i + 1 :]:
            if a.body == b.body or a.at != b.at:
                continue
            shared = _symbols(a) & _symbols(b) & unknowns
            if not shared:
                continue
            if all(sympy.expand(x + y) == 0 for x, y in zip(a.vector, b.vector, strict=True)):
                continue
            same = all(sympy.expand(x - y) == 0 for x, y in zip(a.vector, b.vector, strict=True))
            names = ", ".join(sorted(map(str, shared)))
            out.append(
                f"forces {a.name!r} on {a.body} and {b.name!r} on {b.body} act at {a.at} and "
                f"share {names}, but they are not equal and opposite"
                + (" — they have the same sign on both bodies" if same else "")
                + f"; by Newton's third law {b.name} should be the negative of {a.name}"
            )
    return out


def _symbols(force: ForceModel) -> set[sympy.Symbol]:
    return set().union(*(c.free_symbols for c in force.vector))


def weights_drawn_twice(model: Model) -> list[str]:
    """A sentence for each body whose weight is both a force of its own and the weight
    ``gravity:`` adds: the scene then has it twice (a slip, not two forces)."""
    weights = {f.body: f for f in model.forces if f.kind == "weight"}
    out = []
    for f in model.forces:
        w = weights.get(f.body)
        if f.kind != "applied" or w is None:
            continue
        if all(vanishes(x - y) for x, y in zip(f.vector, w.vector, strict=True)):
            out.append(
                f"the weight of {f.body} is drawn twice: as the force {f.name!r} and by "
                "gravity:, which adds every body's weight — keep one of them"
            )
    return out
