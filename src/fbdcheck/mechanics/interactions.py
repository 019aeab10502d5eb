"""Newton's third law for bodies drawn separately.

Two forces declared one per body, at the same point, sharing unknown
components are the two sides of one interaction: they must be equal and
opposite. (A force declared with ``between:`` is opposite by construction.)
"""

from __future__ import annotations

import sympy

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
